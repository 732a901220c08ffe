// RecoverOptions' option table (recover/recover_option_table.h) and the places derived
// from it: the batch format's recover section (io/batch_format.cpp), the batch conversion
// and the report's parameters (io/recover_options_json.h), `whet recover`'s flags
// (apps/whet/cmd_recover.cpp), the published schema (docs/batch.schema.json) and the option
// pages (docs/batch-format.md, recover.md, recognition.md: named at all). A new
// option written into the table but missing from one of them, or a place listing an
// option the table lacks, fails here.
#include "recover/recover_option_table.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "io/batch_format.h"
#include "io/recover_options_json.h"
#include "kernel/errors.h"
#include "tests/cli_test_support.h"

namespace {

using whet::OptionKind;
using whet::RecoverOptionSpec;
using whet::test::run_whet;
using whet::test::slurp;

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
    if (s.cli.kind == whet::CliCheck::Kind::Flag)
      CHECK(whet::option_kind(s) == OptionKind::Boolean);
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
      if constexpr (std::is_same_v<T, bool>)
        field = !field;
      else
        field = static_cast<T>(field + 1);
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

// A flag's help that states its default ("(default true", "(default 0.25") states the
// member's: session 28's --rim-far-planes-corners said "default false" for an option on by
// default. The stated value is the word after "(default " ("90" of "(default 90 = any fan");
// a help whose word is not a plain number or boolean (a quoted string) is not checked.
TEST_CASE("option table: the default a flag's help states is the member's default") {
  const whet::RecoverOptions defaults;
  int checked = 0;
  for (const RecoverOptionSpec& s : whet::recover_option_table()) {
    const std::string help(s.help);
    const std::size_t at = help.find("(default ");
    if (at == std::string::npos) continue;
    const std::string rest = help.substr(at + 9);
    const std::size_t end = rest.find_first_of(";,): ");
    const std::string stated = rest.substr(0, end);
    CAPTURE(qualified(s));
    CAPTURE(stated);
    whet::visit_option(defaults, s, [&](const auto& field) {
      using T = std::remove_cvref_t<decltype(field)>;
      if constexpr (std::is_same_v<T, bool>) {
        CHECK((stated == "true" || stated == "false"));
        CHECK(field == (stated == "true"));
        ++checked;
      } else {
        char* parse_end = nullptr;
        const double v = std::strtod(stated.c_str(), &parse_end);
        if (parse_end == stated.c_str() || *parse_end != '\0') return;  // not a plain value
        CHECK(static_cast<double>(field) == doctest::Approx(v).epsilon(1e-9));
        ++checked;
      }
    });
  }
  CHECK(checked >= 40);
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

// ---- the batch format's recover section (io/batch_format.cpp) ----

namespace {

// The table's entries with a place bit, qualified.
std::set<std::string> keys_with(unsigned place) {
  std::set<std::string> out;
  for (const RecoverOptionSpec& s : whet::recover_option_table())
    if (s.places & place) out.insert(qualified(s));
  return out;
}

// The keys the batch format knows in a section, from its unknown-key message
// ("... (known: a, b, c)").
std::set<std::string> batch_known_keys(const nlohmann::json& options) {
  const std::vector<std::string> errors = whet::check_batch_options(options, "");
  REQUIRE(errors.size() == 1);
  const std::string& e = errors[0];
  const auto from = e.find("(known: ");
  REQUIRE(from != std::string::npos);
  std::set<std::string> out;
  std::string list = e.substr(from + 8, e.size() - from - 9);
  for (std::size_t at = 0; at <= list.size();) {
    const auto comma = std::min(list.find(", ", at), list.size());
    out.insert(list.substr(at, comma - at));
    at = comma + 2;
  }
  return out;
}

std::string g17(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

TEST_CASE("option table: the batch format's recover keys are the table's kInBatch entries") {
  std::set<std::string> recover, recognition;
  for (const std::string& k : keys_with(whet::kInBatch))
    (k.rfind("recognition.", 0) == 0 ? recognition : recover).insert(k.substr(k.rfind('.') + 1));
  recover.insert({"post_filter", "recognition"});  // the enum by hand; the nested section
  CHECK(batch_known_keys({{"recover", {{"no_such_option", 1}}}}) == recover);
  CHECK(batch_known_keys({{"recover", {{"recognition", {{"no_such_option", 1}}}}}}) == recognition);
}

TEST_CASE("option table: the batch format checks each entry's kind and range, naming the range") {
  for (const RecoverOptionSpec& s : whet::recover_option_table()) {
    if (!(s.places & whet::kInBatch)) continue;
    CAPTURE(qualified(s));
    auto options = [&](const nlohmann::json& v) {
      return whet::is_recognition_option(s)
                 ? nlohmann::json{{"recover", {{"recognition", {{s.key, v}}}}}}
                 : nlohmann::json{{"recover", {{s.key, v}}}};
    };
    auto errors = [&](const nlohmann::json& v) {
      return whet::check_batch_options(options(v), "");
    };
    const OptionKind kind = whet::option_kind(s);
    if (kind == OptionKind::Boolean) {
      CHECK(errors(true).empty());
      CHECK(errors(1).size() == 1);
      continue;
    }
    CHECK(errors("1").size() == 1);
    if (kind == OptionKind::Integer) CHECK(errors(0.5).size() == 1);
    const std::string rule = ": must be " + s.range.describe() + ", got ";
    for (const bool low : {true, false}) {
      const double end = low ? s.range.min : s.range.max;
      if (!std::isfinite(end)) continue;
      const bool open = low ? s.range.min_open : s.range.max_open;
      const double step = kind == OptionKind::Integer ? 1.0 : std::max(1e-6, std::abs(end) * 1e-9);
      const double outside = low ? end - step : end + step;
      const nlohmann::json at_end =
          kind == OptionKind::Integer ? nlohmann::json(std::llround(end)) : nlohmann::json(end);
      const nlohmann::json beyond = kind == OptionKind::Integer
                                        ? nlohmann::json(std::llround(outside))
                                        : nlohmann::json(outside);
      CHECK(errors(at_end).empty() == !open);
      const auto e = errors(beyond);
      REQUIRE(e.size() == 1);
      CHECK_MESSAGE(e[0].find(rule) != std::string::npos,
                    e[0] << " lacks " << rule << " (" << g17(outside) << ")");
    }
  }
}

// ---- the batch section read into RecoverOptions (io/recover_options_json.h) ----

namespace {

// The entry's value in `o` as a double (a boolean: 0 or 1).
double value_of(const whet::RecoverOptions& o, const RecoverOptionSpec& s) {
  return whet::visit_option(o, s, [](const auto& field) { return static_cast<double>(field); });
}

// A value of the entry other than `d` (its default) that its range, and its CLI check
// when it has a flag, allow.
double other_value(const RecoverOptionSpec& s, double d) {
  const OptionKind kind = whet::option_kind(s);
  if (kind == OptionKind::Boolean) return d == 0.0 ? 1.0 : 0.0;
  const whet::CliCheck c = s.flag.empty() ? whet::CliCheck::none() : whet::cli_check(s);
  auto allowed = [&](double v) {
    if (!s.range.contains(v)) return false;
    if (c.kind == whet::CliCheck::Kind::Range && !(v >= c.min && v <= c.max)) return false;
    if (c.kind == whet::CliCheck::Kind::NonNegative && v < 0.0) return false;
    if (c.kind == whet::CliCheck::Kind::Positive && !(v > 0.0)) return false;
    return true;
  };
  const double step = kind == OptionKind::Integer ? 1.0 : 0.03125 * std::max(1.0, std::abs(d));
  for (const double v : {d + step, d - step, std::max(s.range.min, 0.0) + 0.5})
    if (v != d && allowed(v)) return v;
  FAIL("no other value for " << s.key);
  return d;
}

}  // namespace

TEST_CASE("option table: every batch option set in a recover section reaches its member") {
  const whet::RecoverOptions defaults;
  nlohmann::json section = {{"recognition", nlohmann::json::object()}};
  for (const RecoverOptionSpec& s : whet::recover_option_table()) {
    if (!(s.places & whet::kInBatch)) continue;
    const double v = other_value(s, value_of(defaults, s));
    nlohmann::json& into = whet::is_recognition_option(s) ? section["recognition"] : section;
    const OptionKind kind = whet::option_kind(s);
    into[std::string(s.key)] = kind == OptionKind::Boolean   ? nlohmann::json(v != 0.0)
                               : kind == OptionKind::Integer ? nlohmann::json(std::llround(v))
                                                             : nlohmann::json(v);
  }
  REQUIRE(whet::check_batch_options({{"recover", section}}, "").empty());
  const whet::RecoverOptions o = whet::recover_options_from_json(section);
  for (const RecoverOptionSpec& s : whet::recover_option_table()) {
    CAPTURE(qualified(s));
    const double d = value_of(defaults, s);
    if (s.places & whet::kInBatch)
      CHECK(value_of(o, s) == other_value(s, d));
    else
      CHECK(value_of(o, s) == d);  // not a batch key: untouched
  }
  CHECK(o.post_filter == whet::PostFilter::Automatic);
  CHECK(whet::recover_options_from_json({{"post_filter", "never"}}).post_filter ==
        whet::PostFilter::Never);
}

// ---- the report's parameters (io/recover_options_json.h, whet recover --report) ----

TEST_CASE("option table: the report's parameters are the table's kInReport entries") {
  const whet::RecoverOptions o;
  const nlohmann::json p = whet::recover_options_json(o);
  std::set<std::string> keys;
  for (const auto& [k, v] : p.items())
    if (k != "recognition") keys.insert(k);
  for (const auto& [k, v] : p.at("recognition").items()) keys.insert("recognition." + k);
  std::set<std::string> expected;
  for (const RecoverOptionSpec& s : whet::recover_option_table())
    if (s.places & whet::kInReport)
      expected.insert((whet::reported_in_recognition(s) ? "recognition." : "") +
                      std::string(s.key));
  CHECK(keys == expected);
  CHECK(p.at("recognition").at("plain_check_on_noisy_input") == o.plain_check_on_noisy_input);
  CHECK(p.at("tau_min_agreeing") == o.recognition.tau_min_agreeing);
  CHECK(p.at("sigma_c_rel") == o.sigma_c_rel);
  CHECK(p.at("recognition").at("sigma_c_rel") == o.recognition.sigma_c_rel);
}

// ---- whet recover's flags (apps/whet/cmd_recover.cpp) ----

TEST_CASE(
    "option table: whet recover registers every flag of the table, and no other but its own") {
  whet::test::Scratch scratch("whet_option_table_help");
  const auto log = scratch.dir / "help.txt";
  REQUIRE(run_whet("recover --help", log) == 0);
  std::set<std::string> listed;
  std::istringstream help(slurp(log));
  for (std::string line; std::getline(help, line);) {
    const auto at = line.find_first_not_of(' ');
    if (at == std::string::npos || at > 2 || line[at] != '-') continue;
    const auto dd = line.find("--", at);
    if (dd == std::string::npos) continue;
    listed.insert(line.substr(dd, line.find_first_of(" ,", dd) - dd));
  }
  std::set<std::string> expected = {
      "--help",        "--output",      "--report",        "--weld",
      "--post-filter", "--sliver-edge", "--geometry-hold", "--geometry-hold-check",
      "--quiet"};  // the command's own (see the option table's file comment)
  for (const RecoverOptionSpec& s : whet::recover_option_table())
    if (!s.flag.empty()) expected.insert(std::string(s.flag));
  CHECK(listed == expected);
}

TEST_CASE("option table: each flag sets its member (read back from the report's parameters)") {
  whet::test::Scratch scratch("whet_option_table_flags");
  const whet::RecoverOptions defaults;
  std::string args;
  std::vector<std::pair<std::string, double>> expect;  // report key -> value
  for (const RecoverOptionSpec& s : whet::recover_option_table()) {
    if (s.flag.empty() || !(s.places & whet::kInReport)) continue;
    const double v = other_value(s, value_of(defaults, s));
    if (whet::cli_check(s).kind == whet::CliCheck::Kind::Flag) {
      REQUIRE(v == 1.0);
      args += " " + std::string(s.flag);
    } else {
      args +=
          " " + std::string(s.flag) + " " +
          (whet::option_kind(s) == OptionKind::Boolean ? std::string(v != 0.0 ? "true" : "false")
                                                       : g17(v));
    }
    expect.emplace_back(
        (whet::reported_in_recognition(s) ? "recognition/" : "") + std::string(s.key), v);
  }
  REQUIRE(expect.size() > 50);
  const auto report = scratch.dir / "report.json";
  const int rc =
      run_whet("recover " + std::string(WHET_SOURCE_DIR) + "/tests/data/cube_groups.obj -o " +
                   (scratch.dir / "out.obj").string() + " --report " + report.string() + args,
               scratch.dir / "log.txt");
  CAPTURE(slurp(scratch.dir / "log.txt"));
  REQUIRE((rc == 0 || rc == 1));  // 1: topology changed on this tiny cube; the report is written
  const nlohmann::json p = nlohmann::json::parse(slurp(report)).at("parameters");
  for (const auto& [key, v] : expect) {
    CAPTURE(key);
    const nlohmann::json& got = p.at(nlohmann::json::json_pointer("/" + key));
    CHECK((got.is_boolean() ? (got.get<bool>() ? 1.0 : 0.0) : got.get<double>()) == v);
  }
}

// ---- RecoverOptions' validation (recover_sharp_edges' check_options) ----

TEST_CASE(
    "option table: the validation refuses a value beyond each kValidated entry's range, naming "
    "it") {
  int checked = 0;
  for (const RecoverOptionSpec& s : whet::recover_option_table()) {
    if (!(s.places & whet::kValidated)) continue;
    CAPTURE(qualified(s));
    CHECK(!whet::is_recognition_option(s));  // RecognitionOptions has its own check
    const whet::RecoverOptions defaults;
    CHECK_NOTHROW(whet::check_option_ranges(defaults));
    for (const bool low : {true, false}) {
      const double end = low ? s.range.min : s.range.max;
      const bool integer = whet::option_kind(s) == OptionKind::Integer;
      double beyond =
          end + (low ? -1.0 : 1.0) * (integer ? 1.0 : std::max(1e-6, std::abs(end) * 1e-9));
      if (!std::isfinite(end)) {
        if (integer) continue;  // an int cannot be infinite
        beyond = low ? -INFINITY : INFINITY;
      }
      if (integer && (beyond > 2e9 || beyond < -2e9)) continue;
      whet::RecoverOptions o;
      whet::visit_option(o, s, [&](auto& field) {
        field = static_cast<std::remove_reference_t<decltype(field)>>(beyond);
      });
      const std::string want =
          "RecoverOptions." + std::string(s.key) + " must be " + s.range.describe();
      CHECK_THROWS_WITH_AS(whet::check_option_ranges(o), doctest::Contains(want.c_str()),
                           whet::InvalidInput);
      ++checked;
    }
  }
  CHECK(checked > 40);
  // and recover_sharp_edges() runs the check before anything else
  whet::RecoverOptions o;
  o.slot_hold_share = 1.5;
  whet::PatchComplex empty;
  CHECK_THROWS_WITH_AS(whet::recover_sharp_edges(empty, o),
                       doctest::Contains("slot_hold_share must be >= 0 and <= 1"),
                       whet::InvalidInput);
}

// ---- docs/batch.schema.json (written by hand, checked here) ----

TEST_CASE(
    "option table: the schema documents every batch entry with its kind and range, and nothing "
    "else") {
  std::ifstream in(std::string(WHET_SOURCE_DIR) + "/docs/batch.schema.json");
  REQUIRE(in);
  const nlohmann::json schema = nlohmann::json::parse(in);
  const nlohmann::json& recover =
      schema.at("$defs").at("options").at("properties").at("recover").at("properties");
  const nlohmann::json& recognition = recover.at("recognition").at("properties");
  std::set<std::string> documented;
  for (const auto& [k, v] : recover.items())
    if (k != "recognition" && k != "post_filter") documented.insert(k);
  for (const auto& [k, v] : recognition.items()) documented.insert("recognition." + k);
  CHECK(documented == keys_with(whet::kInBatch));
  CHECK(recover.at("post_filter").at("enum") == nlohmann::json({"automatic", "always", "never"}));
  for (const RecoverOptionSpec& s : whet::recover_option_table()) {
    if (!(s.places & whet::kInBatch)) continue;
    CAPTURE(qualified(s));
    const nlohmann::json& from = whet::is_recognition_option(s) ? recognition : recover;
    if (!from.contains(s.key)) continue;  // reported above
    const nlohmann::json& p = from.at(std::string(s.key));
    const OptionKind kind = whet::option_kind(s);
    CHECK(p.at("type") == (kind == OptionKind::Boolean   ? "boolean"
                           : kind == OptionKind::Integer ? "integer"
                                                         : "number"));
    if (kind == OptionKind::Boolean) continue;
    // an end: (inclusive key, exclusive key, value, open); counts' kOptionMaxCount is no bound
    auto check_end = [&](const char* inclusive, const char* exclusive, double end, bool open) {
      const bool bound = std::isfinite(end) && std::abs(end) < whet::kOptionMaxCount;
      CHECK(p.contains(inclusive) == (bound && !open));
      CHECK(p.contains(exclusive) == (bound && open));
      if (bound) CHECK(p.at(open ? exclusive : inclusive).get<double>() == end);
    };
    check_end("minimum", "exclusiveMinimum", s.range.min, s.range.min_open);
    check_end("maximum", "exclusiveMaximum", s.range.max, s.range.max_open);
  }
}

// ---- docs/batch-format.md, recover.md and recognition.md (prose: presence only) ----

TEST_CASE(
    "option table: the batch format page names every batch key, the recover and recognition "
    "pages every option") {
  const std::string docs = std::string(WHET_SOURCE_DIR) + "/docs/";
  const std::string batch_page = slurp(docs + "batch-format.md");
  const std::string recover_page = slurp(docs + "recover.md");
  const std::string recognition_page = slurp(docs + "recognition.md");
  REQUIRE(!batch_page.empty());
  REQUIRE(!recover_page.empty());
  REQUIRE(!recognition_page.empty());
  auto names = [](const std::string& page, std::string_view word) {
    return page.find("`" + std::string(word) + "`") != std::string::npos ||
           page.find("`" + std::string(word) + " ") != std::string::npos;  // `--flag X`
  };
  for (const RecoverOptionSpec& s : whet::recover_option_table()) {
    CAPTURE(qualified(s));
    if (s.places & whet::kInBatch) CHECK(names(batch_page, s.key));
    // a RecognitionOptions member is documented with recognition, the others with recover
    const std::string& page = whet::is_recognition_option(s) ? recognition_page : recover_page;
    CHECK((names(page, s.key) || (!s.flag.empty() && names(page, s.flag))));
  }
}
