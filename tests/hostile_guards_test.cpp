// Resource guards and signal cleanup (issue 11): a file that declares more triangles than
// --max-triangles or more memory than --max-memory is refused with a clear IoError before
// anything big is allocated; a device is not read; a process killed by SIGINT/SIGTERM
// leaves no temporary or partial output behind.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "io/atomic_file.h"
#include "io/batch_runner.h"
#include "io/mesh_io.h"
#include "io/resource_limits.h"
#include "io/signal_cleanup.h"
#include "io/volume_io.h"
#include "kernel/errors.h"
#include "tests/cli_test_support.h"

namespace fs = std::filesystem;

namespace {

// Sets the process-wide limits for one test and restores them.
struct LimitsScope {
  whet::ResourceLimits saved = whet::resource_limits();
  ~LimitsScope() { whet::resource_limits() = saved; }
};

std::string off_with_faces(int faces) {
  std::string s = "OFF\n3 " + std::to_string(faces) + " 0\n0 0 0\n1 0 0\n0 1 0\n";
  for (int i = 0; i < faces; ++i) s += "3 0 1 2\n";
  return s;
}

std::size_t files_in(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}));
}

}  // namespace

TEST_CASE("guards: a mesh over --max-triangles is refused by its header, naming the limit") {
  LimitsScope scope;
  const std::string off = off_with_faces(20);
  CHECK_NOTHROW(whet::parse_off(off, "a.off"));
  whet::resource_limits().max_triangles = 10;
  CHECK_THROWS_WITH_AS(whet::parse_off(off, "a.off"), doctest::Contains("a.off:2: 20 triangles is more than the limit of 10 triangles (--max-triangles)"),
                       whet::IoError);
  // a PLY header is checked before its body is read (the body here is missing)
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1000\nproperty list uchar int vertex_indices\nend_header\n" +
                          std::string(8000, ' ');
  CHECK_THROWS_WITH_AS(whet::parse_ply(ply, "b.ply"), doctest::Contains("--max-triangles"), whet::IoError);
}

TEST_CASE("guards: a mesh whose estimated memory exceeds --max-memory is refused") {
  LimitsScope scope;
  whet::resource_limits().max_memory_bytes = 10 * 1024;  // 10 KiB: 10 triangles at 1 KiB each
  CHECK_NOTHROW(whet::parse_off(off_with_faces(5), "a.off"));
  CHECK_THROWS_WITH_AS(whet::parse_off(off_with_faces(20), "a.off"),
                       doctest::Contains("a model of 20 triangles needs about 20 KiB of memory, the limit is 10 KiB (--max-memory)"),
                       whet::IoError);
  // the default budget is what the machine has: a sane positive number here
  CHECK(whet::available_memory_bytes() > (64u << 20));
}

TEST_CASE("guards: devices are not read (a mesh or volume named after /dev/zero would never end)") {
  whet::test::Scratch scratch("whet_guards_dev");
  fs::create_symlink("/dev/zero", scratch.dir / "zero.stl");
  fs::create_symlink("/dev/zero", scratch.dir / "zero.vtk");
  CHECK_THROWS_WITH_AS(whet::read_mesh(scratch.dir / "zero.stl"), doctest::Contains("is a device"), whet::IoError);
  CHECK_THROWS_WITH_AS(whet::read_volume(scratch.dir / "zero.vtk"), doctest::Contains("is a device"), whet::IoError);
}

TEST_CASE("guards: live temporary outputs are registered and removed by the signal cleanup") {
  whet::test::Scratch scratch("whet_guards_tmp");
  const std::size_t before = whet::registered_temporaries();
  {
    whet::AtomicFile f(scratch.dir / "out.ply");
    f.write("partial");
    CHECK(whet::registered_temporaries() == before + 1);
    CHECK(fs::exists(f.temporary()));
    CHECK(whet::remove_registered_temporaries() >= 1);
    CHECK_FALSE(fs::exists(f.temporary()));
  }
  CHECK(whet::registered_temporaries() == before);
  {
    whet::AtomicFile f(scratch.dir / "done.ply");
    f.write("complete");
    f.commit();
    CHECK(whet::registered_temporaries() == before);
  }
  CHECK(whet::test::slurp(scratch.dir / "done.ply") == "complete");
}

TEST_CASE("guards: a process killed by SIGTERM or SIGINT while writing leaves no file behind") {
  for (const int sig : {SIGTERM, SIGINT}) {
    CAPTURE(sig);
    whet::test::Scratch scratch("whet_guards_sig" + std::to_string(sig));
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      whet::install_signal_cleanup();
      whet::AtomicFile f(scratch.dir / "out.ply");
      f.write("half of a mesh");
      std::raise(sig);
      ::_exit(0);  // not reached: the handler re-raises with the default action
    }
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);
    CHECK(files_in(scratch.dir) == 0);
  }
}

TEST_CASE("guards: whet --max-triangles and --max-memory refuse a model with a clear error and no output") {
  whet::test::Scratch scratch("whet_guards_cli");
  const std::string model = std::string(WHET_SOURCE_DIR) + "/models/inputs/default_64.obj";
  const auto out = scratch.dir / "out.ply", log = scratch.dir / "log.txt";
  CHECK(whet::test::run_whet("--max-triangles 1000 recover " + model + " -o " + out.string(), log) == 1);
  CHECK(whet::test::slurp(log).find("15008 triangles is more than the limit of 1000 triangles (--max-triangles)") !=
        std::string::npos);
  CHECK(whet::test::run_whet("--max-memory 2 compare " + model + " " + model, log) == 1);
  CHECK(whet::test::slurp(log).find("(--max-memory)") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  CHECK(files_in(scratch.dir) == 1);  // the log only
}

TEST_CASE("guards: whet killed by SIGTERM during a job exits by that signal with no output") {
  whet::test::Scratch scratch("whet_guards_kill");
  const std::string model = std::string(WHET_SOURCE_DIR) + "/models/inputs/default_64.obj";
  const auto out = scratch.dir / "out.ply";
  const std::string cmd = std::string(WHET_BINARY_PATH) + " recover -q " + model + " -o " + out.string() +
                          " 2>/dev/null & pid=$!; sleep 0.3; kill -TERM $pid; wait $pid; echo $? > " +
                          (scratch.dir / "rc").string();
  REQUIRE(std::system(cmd.c_str()) == 0);
  const int rc = std::stoi(whet::test::slurp(scratch.dir / "rc"));
  // Killed (128 + 15) with nothing written, or -- on a machine fast enough to finish
  // within 0.3 s -- a complete output: never a partial or temporary file.
  if (rc == 143) {
    CHECK(files_in(scratch.dir) == 1);  // rc only
  } else {
    CHECK(rc == 0);
    CHECK(fs::file_size(out) > 1000);
    CHECK(files_in(scratch.dir) == 2);
  }
}

TEST_CASE("guards: a second signal during whet batch still removes the temporaries") {
  // Regression: StopOnSignals used SA_RESETHAND, so the second SIGINT/SIGTERM took the
  // default action and skipped the cleanup handler installed before it.
  whet::test::Scratch scratch("whet_guards_batch_sig");
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    whet::install_signal_cleanup();
    whet::StopOnSignals stop;
    whet::AtomicFile f(scratch.dir / "job.ply");
    f.write("half of a mesh");
    std::raise(SIGTERM);  // first: only sets the flag
    if (!stop.flag()->load()) ::_exit(3);
    std::raise(SIGTERM);  // second: the cleanup handler, then the default action
    ::_exit(4);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFSIGNALED(status));
  if (WIFEXITED(status)) CHECK(WEXITSTATUS(status) == 0);  // shows 3 or 4 when it went wrong
  CHECK(files_in(scratch.dir) == 0);
}
