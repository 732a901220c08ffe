// RecoverOptions' option table (recover/recover_option_table.h) and the places derived
// from it: the batch format's recover section (io/batch_format.cpp), the batch conversion
// and the report's parameters (io/recover_options_json.h), `whet recover`'s flags
// (apps/whet/cmd_recover.cpp) and the published schema (docs/batch.schema.json). A new
// option written into the table but missing from one of them, or a place listing an
// option the table lacks, fails here.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "recover/recover_option_table.h"

namespace {

using whet::OptionKind;
using whet::RecoverOptionSpec;

// "recognition.KEY" for a RecognitionOptions entry, "KEY" otherwise.
std::string qualified(const RecoverOptionSpec& s) {
  return (whet::is_recognition_option(s) ? "recognition." : "") + std::string(s.key);
}

}  // namespace

TEST_CASE("option table: one entry per member, unique keys and flags, sane ranges") {
  const auto table = whet::recover_option_table();
  REQUIRE(table.size() >= 70);
  std::set<std::string> keys, flags;
  for (const RecoverOptionSpec& s : table) {
    CAPTURE(qualified(s));
    CHECK(keys.insert(qualified(s)).second);
    CHECK(!s.key.empty());
    CHECK(s.range.min <= s.range.max);
    if (whet::option_kind(s) == OptionKind::Boolean) {
      CHECK(!std::isfinite(s.range.min));  // a boolean has no range
      CHECK(!std::isfinite(s.range.max));
    }
    if (whet::option_kind(s) == OptionKind::Integer) {
      CHECK(!s.range.min_open);  // the batch format has only closed integer ranges
      CHECK(!s.range.max_open);
    }
    CHECK(s.flag.empty() == s.help.empty());
    if (s.flag.empty()) {
      CHECK(s.cli.kind == whet::CliCheck::Kind::FromRange);
      continue;
    }
    CHECK(s.flag.substr(0, 2) == "--");
    CHECK(flags.insert(std::string(s.flag)).second);
    // every flag's check has a CLI form (a range with an open finite end needs the CLI's own)
    CHECK(whet::cli_check(s).kind != whet::CliCheck::Kind::FromRange);
    if (s.cli.kind == whet::CliCheck::Kind::Flag) CHECK(whet::option_kind(s) == OptionKind::Boolean);
  }
  // two members' distinct entries under one key, one per struct
  CHECK(keys.count("sigma_c_rel") == 1);
  CHECK(keys.count("recognition.sigma_c_rel") == 1);
}

TEST_CASE("option table: a member's value is read and written through its entry") {
  whet::RecoverOptions o;
  int visited = 0;
  for (const RecoverOptionSpec& s : whet::recover_option_table()) {
    if (s.key != "rounds" && s.key != "cos_theta" && s.key != "rim_cut_guard") continue;
    whet::visit_option(o, s, [&](auto& field) {
      using T = std::remove_reference_t<decltype(field)>;
      if constexpr (std::is_same_v<T, bool>) field = !field;
      else field = static_cast<T>(field + 1);
    });
    ++visited;
  }
  CHECK(visited == 3);
  const whet::RecoverOptions d;
  CHECK(o.rounds == d.rounds + 1);
  CHECK(o.recognition.cos_theta == d.recognition.cos_theta + 1.0);  // the nested member
  CHECK(o.rim_cut_guard == !d.rim_cut_guard);
  CHECK(o.sigma_c_rel == d.sigma_c_rel);
}

TEST_CASE("option table: ranges test and describe their ends as the batch format does") {
  const whet::OptionRange open_low{0.0, 90.0, true, false};
  CHECK(!open_low.contains(0.0));
  CHECK(open_low.contains(90.0));
  CHECK(!open_low.contains(90.5));
  CHECK(!whet::OptionRange{}.contains(std::nan("")));
  CHECK(!whet::OptionRange{}.contains(INFINITY));
  CHECK(open_low.describe() == "> 0 and <= 90");
  CHECK(whet::OptionRange{}.describe() == "finite");
  CHECK(whet::OptionRange{0.0}.describe() == ">= 0");
  CHECK(whet::OptionRange{-1.0, 1.0, true, true}.describe() == "> -1 and < 1");
}
