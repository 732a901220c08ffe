# One benchmark program per bench/*.cpp (each has its own main), linked to every library.
file(GLOB WHET_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${WHET_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE whet::io whet::recover)
  whet_target_options(${name})
endforeach()
