// Every step time of a recovering run in one list (task rt18, session 18;
// recover/recover_timings.h): the JSON report of `whet recover --report` and `whet batch`'s
// recover step figures list the same `seconds` keys, one per RecoverTimings field (before,
// the batch listed a subset without slivers, compaction, untangle, fold_collapse, checks).
#include <doctest/doctest.h>

#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli_test_support.h"
#include "io/mesh_io.h"
#include "kernel/resampling.h"
#include "recover/recover_timings.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

std::set<std::string> entry_keys() {
  std::set<std::string> keys;
  for (const auto& [key, value] : timing_entries(RecoverTimings{})) keys.insert(key);
  return keys;
}

std::set<std::string> keys_of(const nlohmann::json& j) {
  std::set<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.insert(key);
  return keys;
}

}  // namespace

TEST_CASE("timing_entries: one distinct key per RecoverTimings field, with its value") {
  static_assert(sizeof(RecoverTimings) % sizeof(double) == 0);
  const auto entries = timing_entries(RecoverTimings{});
  CHECK(entries.size() == sizeof(RecoverTimings) / sizeof(double));  // a new field needs its key
  CHECK(entry_keys().size() == entries.size());
  RecoverTimings t;
  t.fold_collapse = 2.5;
  t.final_steps = 3.5;
  t.untangle = 1.5;
  for (const auto& [key, value] : timing_entries(t)) {
    if (std::string(key) == "fold_collapse") CHECK(value == 2.5);
    if (std::string(key) == "final_steps") CHECK(value == 3.5);
    if (std::string(key) == "untangle") CHECK(value == 1.5);
  }
}

TEST_CASE("whet recover --report and whet batch list the same step times") {
  const test::Scratch scratch("whet_recover_timings");
  const auto in = scratch.dir / "cube.obj", out = scratch.dir / "out.obj", report = scratch.dir / "r.json",
             log = scratch.dir / "log";
  write_mesh(in, test::harness_input("rotated_cube", ResamplingOptions{}, 24));
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --report " + report.string(), log) ==
          0);
  const auto j = nlohmann::json::parse(test::slurp(report));
  CHECK(keys_of(j.at("seconds")) == entry_keys());
  CHECK(j.at("seconds").at("final_steps").get<double>() >= 0.0);
  CHECK(j.at("seconds").at("final_steps").get<double>() <= j.at("seconds").at("total").get<double>());
  CHECK(j.at("shared_point_retry").contains("seconds_counts"));
  CHECK(j.at("shared_point_retry").contains("seconds_retry"));

  const nlohmann::json batch = {
      {"version", 1},
      {"jobs",
       {{{"name", "cube"},
         {"input", in.string()},
         {"steps", {"recover"}},
         {"outputs", {{"mesh", (scratch.dir / "b.obj").string()}}}}}}};
  std::ofstream(scratch.dir / "jobs.json") << batch.dump(2);
  const auto batch_report = scratch.dir / "jobs.report.json";
  REQUIRE(test::run_whet("batch " + (scratch.dir / "jobs.json").string() + " -o " + batch_report.string(), log) == 0);
  const auto b = nlohmann::json::parse(test::slurp(batch_report));
  bool found = false;
  for (const auto& step : b.at("jobs").at(0).at("steps"))
    if (step.at("name") == "recover") {
      found = true;
      CHECK(keys_of(step.at("figures").at("seconds")) == entry_keys());
      CHECK(step.at("figures").at("seconds").at("total").get<double>() > 0.0);
    }
  CHECK(found);
}
