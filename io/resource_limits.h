#pragma once
// Resource guards: a process-wide limit on the size of an input and on the memory a job
// may need, checked by the readers as soon as a file declares its size (OFF/PLY/STL
// headers, the number of triangles an OBJ or ASCII STL turned out to have, a volume's
// node count) and before anything big is allocated, so that a huge or hostile file gives
// a clear IoError instead of an out-of-memory kill. The CLI sets them from --max-triangles
// and --max-memory (apps/whet/main.cpp); docs/hardening.md has the measurements behind
// the per-triangle estimate.
#include <cstdint>
#include <filesystem>
#include <string>

namespace whet {

struct ResourceLimits {
  /// Largest number of triangles an input may declare or have.
  std::uint64_t max_triangles = 50'000'000;
  /// Memory a job may need, bytes; 0 = what the machine has available (MemAvailable of
  /// /proc/meminfo, or the cgroup's memory.max when that is lower).
  std::uint64_t max_memory_bytes = 0;
  /// Peak memory of a job per input triangle, bytes. Measured: whet recover 730 B,
  /// whet compare (two meshes of that size) 910 B per triangle at 357k triangles.
  std::uint64_t bytes_per_triangle = 1024;
  /// Bytes per volume node (the float64 field, the labels and marching cubes' tables).
  std::uint64_t bytes_per_volume_node = 24;
};

/// The process-wide limits (not synchronised: set them before starting work).
ResourceLimits& resource_limits();

/// Bytes of memory available to this process now (see max_memory_bytes), 0 if unknown.
std::uint64_t available_memory_bytes();

/// Throws IoError(file, line) when `triangles` exceeds max_triangles ("... more than the
/// limit of N triangles (--max-triangles)") or the estimated memory exceeds the budget
/// ("needs about X MiB, Y MiB available (--max-memory)").
void check_triangle_budget(std::uint64_t triangles, const std::string& file, std::int64_t line = 0);

/// Before reading a whole file into memory: throws IoError for a device (e.g. /dev/zero,
/// which would never end) and when the file's size exceeds the memory budget.
void check_file_budget(const std::filesystem::path& path);

/// The same memory check for a volume of `nodes` nodes.
void check_volume_budget(std::uint64_t nodes, const std::string& file);

}  // namespace whet
