#pragma once
// Small helpers every `whet` subcommand can use: the `-o PATH` and `--weld TOL` options,
// the encoding option, the check that an output does not overwrite an input, warnings on
// stderr, and a one-line `\r` progress status shown only when stderr is a terminal.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/mesh_io.h"

namespace whet::app {

/// Adds `-o,--output PATH` (required unless `required` is false).
CLI::Option* add_output_option(CLI::App* sub, std::string& path, bool required = true);

/// Adds `--weld TOL`: weld tolerance relative to the bounding-box diagonal, >= 0
/// (0 = exact coordinates, the default when absent).
CLI::Option* add_weld_option(CLI::App* sub, std::optional<double>& tolerance_rel);

/// Adds `--encoding ascii|binary|binary-be` (PLY and STL output; default binary little endian).
CLI::Option* add_encoding_option(CLI::App* sub, std::string& encoding);
/// The Encoding for an --encoding value (validated by CLI11 already).
Encoding parse_encoding(const std::string& value);

/// Checks what writing `output` will create against the files that were read: the
/// output itself was named explicitly by the user (-o) and may be an input; files
/// written implicitly beside it (an OBJ's .mtl) must not be. Throws IoError.
void check_outputs(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs);

/// Option checks for numbers that must be > 0 (`kPositive`) or >= 0 (`kNonNegative`):
/// finite values only. They replace CLI11's PositiveNumber / NonNegativeNumber, whose
/// refusal prints the range's upper end, DBL_MAX, as a 300-digit number; these say
/// "--sigma-c: must be > 0 (got 0)". Shown in --help as POSITIVE / NONNEGATIVE, as before.
extern const CLI::Validator kPositive;
extern const CLI::Validator kNonNegative;

/// Prints "whet: warning: W" on stderr for each warning.
void print_warnings(const std::vector<std::string>& warnings);

/// One-line progress on stderr, redrawn with '\r'; silent when stderr is not a terminal.
class Progress {
 public:
  Progress();
  ~Progress();
  void status(const std::string& text);
  void clear();

 private:
  bool enabled_ = false;
  std::size_t last_width_ = 0;
};

}  // namespace whet::app
