// The number checks of whet's options (apps/whet/cli_common.h kPositive / kNonNegative):
// a refused value is named with the option and the rule, in one short line, never with the
// range's upper end (CLI11's PositiveNumber printed DBL_MAX as a 300-digit number), and the
// command exits 2 (a usage error) without reading the input or writing the output.
#include <doctest/doctest.h>

#include <string>

#include "tests/cli_test_support.h"

namespace fs = std::filesystem;
using whet::test::run_whet;
using whet::test::slurp;

TEST_CASE("cli: refused numbers are named with their rule, exit 2, no output") {
  whet::test::Scratch scratch("whet_cli_numbers");
  const auto log = scratch.dir / "log.txt";
  const auto out = scratch.dir / "out.obj";
  struct Case {
    const char* args;
    const char* message;
  };
  const Case cases[] = {
      {"recover in.obj -o OUT --sigma-c 0", "--sigma-c: must be > 0 (got 0)"},
      {"recover in.obj -o OUT --rim-far-planes -1", "--rim-far-planes: must be >= 0 (got -1)"},
      {"recover in.obj -o OUT --final-slivers-apex nan", "--final-slivers-apex: must be a finite number (got 'nan')"},
      {"recover in.obj -o OUT --sigma-c inf", "--sigma-c: must be a finite number (got 'inf')"},
      {"batch jobs.json -j 0", "--jobs: must be > 0 (got 0)"},
  };
  for (const auto& c : cases) {
    std::string args = c.args;
    if (const auto at = args.find("OUT"); at != std::string::npos) args.replace(at, 3, out.string());
    CAPTURE(args);
    CHECK(run_whet(args, log) == 2);
    const std::string text = slurp(log);
    CHECK(text.find(c.message) != std::string::npos);
    CHECK(text.size() < 200);  // no 300-digit bound
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("cli: accepted numbers pass the checks (zero where allowed, exponents)") {
  whet::test::Scratch scratch("whet_cli_numbers_ok");
  const auto log = scratch.dir / "log.txt";
  // The input does not exist: a value that passes its check gets as far as reading it.
  const std::string missing = (scratch.dir / "missing.obj").string();
  for (const char* opt : {"--rim-far-planes 0", "--sigma-c 1.5e0", "--final-slivers-apex 0.25"}) {
    CAPTURE(opt);
    CHECK(run_whet("recover " + missing + " -o " + (scratch.dir / "o.obj").string() + " " + opt, log) == 1);
    CHECK(slurp(log).find("missing.obj") != std::string::npos);
  }
}
