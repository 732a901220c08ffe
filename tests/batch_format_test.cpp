// Batch file parsing and validation (io/batch_format.h), hashes, shards and report
// merging (io/batch_runner.h), in process.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include <unistd.h>

#include "io/batch_format.h"
#include "io/batch_runner.h"
#include "kernel/errors.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json good_batch() {
  return json::parse(R"({
    "version": 1,
    "defaults": {"recover": {"rounds": 3}, "compare": {"samples": 5000}},
    "jobs": [
      {"name": "a", "input": "in/a.ply", "steps": ["recover", "compare"], "ground_truth": "gt/a.obj",
       "options": {"recover": {"rounds": 2, "recognition": {"cos_theta": 0.7}}},
       "outputs": {"mesh": "out/a.ply", "report": "out/a.json"}},
      {"name": "b", "input": {"volume": "in/b.json"}, "steps": ["isosurface", "recover"],
       "options": {"isosurface": {"iso": 0.5, "inside": "above"}},
       "outputs": {"mesh": "out/b.stl", "intermediate": "out/b-mc.stl"}},
      {"name": "c", "input": "in/c.obj", "steps": ["sample", "recover", "compare"],
       "outputs": {"mesh": "out/c.obj"}}
    ]})");
}

std::string file_error(const json& j) {
  try {
    whet::parse_batch(j, "/data/jobs.json");
  } catch (const whet::IoError& e) {
    return e.what();
  }
  return "";
}

bool has_error(const whet::BatchJob& job, const std::string& text) {
  return std::any_of(job.errors.begin(), job.errors.end(),
                     [&](const std::string& e) { return e.find(text) != std::string::npos; });
}

}  // namespace

TEST_CASE("batch: a valid file parses with defaults merged and paths resolved") {
  const whet::BatchFile b = whet::parse_batch(good_batch(), "/data/jobs.json");
  REQUIRE(b.jobs.size() == 3);
  CHECK(b.errors().empty());
  const auto& a = b.jobs[0];
  CHECK(a.valid());
  CHECK(a.index == 0);
  CHECK(a.input == fs::path("/data/in/a.ply"));
  CHECK(a.input_kind == whet::BatchInputKind::Mesh);
  CHECK(a.ground_truth == fs::path("/data/gt/a.obj"));
  CHECK(a.section("recover").at("rounds") == 2);  // the job overrides the default
  CHECK(a.section("recover").at("recognition").at("cos_theta") == 0.7);
  CHECK(a.section("compare").at("samples") == 5000);  // the default stays
  CHECK(a.outputs() == std::vector<fs::path>{"/data/out/a.ply", "/data/out/a.json"});
  CHECK(b.jobs[1].input_kind == whet::BatchInputKind::Volume);
  CHECK(b.jobs[1].section("recover").at("rounds") == 3);
  CHECK(b.jobs[1].output_intermediate == fs::path("/data/out/b-mc.stl"));
  CHECK(b.jobs[2].steps == std::vector<std::string>{"sample", "recover", "compare"});
  CHECK(whet::manifest_path(a) == fs::path("/data/out/a.ply.whet-manifest.json"));
}

TEST_CASE("batch: errors inside a job carry JSON pointers and leave the other jobs valid") {
  json j = good_batch();
  j["jobs"][0]["steps"] = {"recover", "recovr"};
  j["jobs"][1]["options"]["recover"] = {{"sigma_c_rel", -1.0}, {"rounds", 2.5}, {"sigmac", 1}};
  j["jobs"][1]["options"]["isosurface"]["inside"] = "left";
  j["jobs"][2]["outputs"] = {{"mesh", "out/c.xyz"}};
  j["jobs"][2]["colour"] = "red";
  const whet::BatchFile b = whet::parse_batch(j, "/data/jobs.json");
  REQUIRE(b.jobs.size() == 3);
  CHECK(b.num_invalid() == 3);
  CHECK(has_error(b.jobs[0], "/jobs/0/steps/1: unknown step \"recovr\""));
  CHECK(has_error(b.jobs[1], "/jobs/1/options/recover/sigma_c_rel: must be > 0, got -1.0"));
  CHECK(has_error(b.jobs[1], "/jobs/1/options/recover/rounds: expected an integer, got number"));
  CHECK(has_error(b.jobs[1], "/jobs/1/options/recover/sigmac: unknown option \"sigmac\""));
  CHECK(has_error(b.jobs[1], "/jobs/1/options/isosurface/inside: unknown value \"left\""));
  CHECK(has_error(b.jobs[2], "/jobs/2/outputs/mesh: unknown mesh extension"));
  CHECK(has_error(b.jobs[2], "/jobs/2/colour: unknown member \"colour\""));

  // Step rules.
  json r = good_batch();
  r["jobs"][0]["steps"] = {"compare", "recover"};
  r["jobs"][1]["steps"] = {"recover"};
  r["jobs"][2]["steps"] = {"recover", "sample"};
  const whet::BatchFile c = whet::parse_batch(r, "/data/jobs.json");
  CHECK(has_error(c.jobs[0], "/jobs/0/steps/0: \"compare\" must come after \"recover\""));
  CHECK(has_error(c.jobs[1], "/jobs/1/steps: a volume input needs \"isosurface\" as its first step"));
  CHECK(has_error(c.jobs[1], "/jobs/1/outputs/intermediate: only a job with"));
  CHECK(has_error(c.jobs[2], "/jobs/2/steps/1: \"sample\" must be the first step"));

  json g = good_batch();
  g["jobs"][0].erase("ground_truth");
  CHECK(has_error(whet::parse_batch(g, "/data/jobs.json").jobs[0], "/jobs/0: step \"compare\" needs \"ground_truth\""));
}

TEST_CASE("batch: file-level errors throw IoError naming the file and the pointer") {
  json j = good_batch();
  j["version"] = 2;
  CHECK(file_error(j) == "/data/jobs.json: /version: unsupported version 2 (this build reads version 1)");
  j = good_batch();
  j["jobs"][2]["name"] = "a";
  CHECK(file_error(j).find("/jobs/2/name: duplicate job name \"a\" (also /jobs/0)") != std::string::npos);
  j = good_batch();
  j["jobs"][2]["outputs"]["mesh"] = "out/a.ply";
  CHECK(file_error(j).find("/jobs/2/outputs: \"/data/out/a.ply\" is also written by /jobs/0") != std::string::npos);
  j = good_batch();
  j["defaults"]["recover"]["alpha"] = "big";
  CHECK(file_error(j).find("/defaults/recover/alpha: expected a number, got string") != std::string::npos);
  j = good_batch();
  j["jobs"] = json::array();
  CHECK(file_error(j).find("/jobs: must hold at least one job") != std::string::npos);
  j = good_batch();
  j["job"] = 1;
  CHECK(file_error(j).find("/job: unknown member \"job\"") != std::string::npos);

  // JSON syntax errors give the line.
  const fs::path dir = fs::temp_directory_path() / ("whet-batch-format-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path bad = dir / "bad.json";
  std::ofstream(bad) << "{\n  \"version\": 1,\n  \"jobs\": [\n    {\"name\": \"x\",, }\n  ]\n}\n";
  try {
    whet::load_batch(bad);
    FAIL("no error");
  } catch (const whet::IoError& e) {
    CHECK(e.line() == 4);
    CHECK(std::string(e.what()).find("invalid JSON") != std::string::npos);
  }
  CHECK_THROWS_AS(whet::load_batch(dir / "missing.json"), whet::IoError);
  fs::remove_all(dir);
}

TEST_CASE("batch: FNV-1a 64 matches the reference vectors and chains") {
  CHECK(whet::fnv1a64("") == 0xcbf29ce484222325ull);
  CHECK(whet::fnv1a64("a") == 0xaf63dc4c8601ec8cull);
  CHECK(whet::fnv1a64("foobar") == 0x85944171f73967e8ull);
  CHECK(whet::fnv1a64("bar", whet::fnv1a64("foo")) == whet::fnv1a64("foobar"));
  CHECK(whet::hex64(0xaf63dc4c8601ec8cull) == "af63dc4c8601ec8c");
}

TEST_CASE("batch: shards partition the jobs and merged reports cover each job once") {
  CHECK_THROWS_AS(whet::parse_shard("0/3"), whet::InvalidInput);
  CHECK_THROWS_AS(whet::parse_shard("4/3"), whet::InvalidInput);
  CHECK_THROWS_AS(whet::parse_shard("1/x"), whet::InvalidInput);
  CHECK_THROWS_AS(whet::parse_shard("2"), whet::InvalidInput);
  const std::size_t jobs = 23;
  for (int n = 1; n <= 5; ++n) {
    std::vector<int> owners(jobs, 0);
    for (int k = 1; k <= n; ++k) {
      const whet::Shard s = whet::parse_shard(std::to_string(k) + "/" + std::to_string(n));
      for (std::size_t i = 0; i < jobs; ++i) owners[i] += s.contains(i) ? 1 : 0;
    }
    CHECK(std::all_of(owners.begin(), owners.end(), [](int c) { return c == 1; }));
  }
  // Merge: three disjoint shard reports.
  std::vector<whet::BatchReport> reports;
  for (int k = 1; k <= 3; ++k) {
    whet::BatchReport r;
    r.batch_file = "jobs.json";
    r.batch_hash = "0123456789abcdef";
    r.total_jobs = 7;
    r.shards = {std::to_string(k) + "/3"};
    for (std::size_t i = 0; i < 7; ++i)
      if (i % 3 == std::size_t(k - 1)) {
        whet::JobResult j;
        j.index = i;
        j.name = "j" + std::to_string(i);
        j.status = whet::JobStatus::Succeeded;
        r.jobs.push_back(j);
      }
    reports.push_back(whet::batch_report_from_json(whet::batch_report_json(r)));  // round trip
  }
  const whet::BatchReport m = whet::merge_batch_reports(reports);
  REQUIRE(m.jobs.size() == 7);
  for (std::size_t i = 0; i < 7; ++i) CHECK(m.jobs[i].index == i);
  CHECK(m.missing.empty());
  CHECK(m.all_ok());
  CHECK(m.shards.size() == 3);
  // A missing shard is reported; overlapping shards and other batch files are refused.
  const whet::BatchReport partial = whet::merge_batch_reports({reports[0], reports[2]});
  CHECK(partial.missing == std::vector<std::size_t>{1, 4});
  CHECK_FALSE(partial.all_ok());
  CHECK_THROWS_WITH_AS(whet::merge_batch_reports({reports[0], reports[0]}), doctest::Contains("the shards overlap"),
                       whet::InvalidInput);
  whet::BatchReport other = reports[1];
  other.batch_hash = "ffffffffffffffff";
  CHECK_THROWS_WITH_AS(whet::merge_batch_reports({reports[0], other}), doctest::Contains("another batch file"),
                       whet::InvalidInput);
}

TEST_CASE("batch: every recover option the published schema documents is accepted by the option table") {
  // The schema (docs/batch.schema.json) and the option table are written by hand side by
  // side; a key only in the schema is a documented option the runner rejects (session 15:
  // untangle_shared_point was).
  std::ifstream in(std::string(WHET_SOURCE_DIR) + "/docs/batch.schema.json");
  REQUIRE(in);
  const json schema = json::parse(in);
  const json& recover = schema.at("$defs").at("options").at("properties").at("recover").at("properties");
  REQUIRE(recover.size() > 10);
  for (const auto& [key, spec] : recover.items()) {
    if (key == "recognition" || key == "post_filter") continue;  // a section and a choice, checked below
    json value;
    const std::string type = spec.value("type", std::string());
    if (type == "boolean") value = false;
    else if (type == "integer") value = spec.value("minimum", 0);
    else if (type == "number") value = spec.contains("minimum") ? spec.at("minimum").get<double>() : 0.0;
    else continue;
    const json options = {{"recover", {{key, value}}}};
    // a value the table finds out of range is fine here (the schema gives no exclusive
    // bounds); an unknown key is not
    for (const std::string& e : whet::check_batch_options(options, "/options"))
      CHECK_MESSAGE(e.find("unknown") == std::string::npos, key << ": " << e);
  }
  CHECK(whet::check_batch_options(json{{"recover", {{"post_filter", "never"}}}}, "/options").empty());
}
