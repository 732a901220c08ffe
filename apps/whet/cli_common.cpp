#include "apps/whet/cli_common.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

#include "io/atomic_file.h"
#include "io/model_io.h"

namespace whet::app {

namespace {

// A CLI11 check of a number against 0 (strictly above it unless `zero_allowed`).
CLI::Validator sign_check(bool zero_allowed) {
  const char* name = zero_allowed ? "NONNEGATIVE" : "POSITIVE";
  return CLI::Validator(
      [zero_allowed](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
          return "must be a finite number (got '" + text + "')";
        if (zero_allowed ? value < 0.0 : value <= 0.0)
          return std::string(zero_allowed ? "must be >= 0" : "must be > 0") + " (got " + text + ")";
        return {};
      },
      name, name);
}

}  // namespace

const CLI::Validator kPositive = sign_check(false);
const CLI::Validator kNonNegative = sign_check(true);

CLI::Option* add_output_option(CLI::App* sub, std::string& path, bool required) {
  auto* o = sub->add_option("-o,--output", path, "Output file (written atomically)");
  if (required) o->required();
  return o;
}

CLI::Option* add_weld_option(CLI::App* sub, std::optional<double>& tolerance_rel) {
  return sub
      ->add_option_function<double>(
          "--weld", [&tolerance_rel](const double& v) { tolerance_rel = v; },
          "Weld points closer than TOL x bounding-box diagonal (default: exact coordinates only)")
      ->type_name("TOL")
      ->check(CLI::Range(0.0, 1.0));
}

CLI::Option* add_encoding_option(CLI::App* sub, std::string& encoding) {
  return sub->add_option("--encoding", encoding, "PLY/STL output encoding")
      ->check(CLI::IsMember({"ascii", "binary", "binary-be"}))
      ->default_str("binary");
}

Encoding parse_encoding(const std::string& value) {
  if (value == "ascii") return Encoding::Ascii;
  if (value == "binary-be") return Encoding::BinaryBigEndian;
  return Encoding::BinaryLittleEndian;
}

void check_outputs(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs) {
  check_not_overwriting_input(output, inputs, /*named_explicitly=*/true);
  for (const auto& side : sidecar_outputs(output)) check_not_overwriting_input(side, inputs, false);
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "whet: warning: " << w << '\n';
}

Progress::Progress() : enabled_(::isatty(2) != 0) {}
Progress::~Progress() { clear(); }

void Progress::status(const std::string& text) {
  if (!enabled_) return;
  std::string line = "\r" + text;
  if (text.size() < last_width_) line += std::string(last_width_ - text.size(), ' ');
  std::cerr << line << std::flush;
  last_width_ = text.size();
}

void Progress::clear() {
  if (!enabled_ || last_width_ == 0) return;
  std::cerr << '\r' << std::string(last_width_, ' ') << '\r' << std::flush;
  last_width_ = 0;
}

}  // namespace whet::app
