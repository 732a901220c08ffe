#pragma once
// The option table of RecoverOptions: one entry per option, written once, from which the
// places that list options are derived: the batch format's `recover` section and its
// `recognition` member (io/batch_format.cpp: keys, kinds, ranges), `whet batch`'s
// conversion of that section and `whet recover --report`'s `parameters`
// (io/recover_options_json.h), `whet recover`'s flags, help and checks
// (apps/whet/cmd_recover.cpp), and recover_sharp_edges()' range checks (kValidated).
// tests/recover_option_table_test.cpp checks each of them, and docs/batch.schema.json,
// against it.
//
// An entry names its JSON key, the member it sets (of RecoverOptions, or of its nested
// RecognitionOptions `recognition`), its allowed range (the batch format's), where it
// appears, and its CLI flag and help when `whet recover` has one. The kind (number, integer,
// boolean) follows from the member's type. Options that do not fit stay by hand where they
// are used (docs/recover.md, "The option table"): `post_filter` (an enum; the CLI's
// auto/on/off strings), the CLI's `--geometry-hold` / `--geometry-hold-check` (one choice
// that sets two members), `--sliver-edge` (slivers.max_edge_rel, reported under `slivers`),
// the validation rules that are not one option's range, and the members no place lists
// (progress, geometry_hold_check_rounds, the post-filter's passes, the operators' nested
// option structs ...).
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include "recover/recover_sharp_edges.h"

namespace whet {

/// The kind of an option's value, as the batch format names it.
enum class OptionKind { Number, Integer, Boolean };

/// An allowed range of values: [min, max] with open (exclusive) or closed ends; an
/// infinite end is no bound. Every allowed value is finite.
struct OptionRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;

  /// True when x is finite and within the bounds.
  bool contains(double x) const;
  /// The rule in words, as the batch format writes it: "> 0", ">= 0 and <= 180",
  /// "finite" (no bound). Bounds are printed with %g.
  std::string describe() const;
};

/// Where an option appears (bits of RecoverOptionSpec::places).
enum RecoverOptionPlace : unsigned {
  /// A key of a batch file's `recover` section (a RecognitionOptions member: of its
  /// `recognition` member).
  kInBatch = 1u,
  /// A key of `whet recover --report`'s `parameters` (a RecognitionOptions member: in its
  /// `recognition` object unless kReportAtTop).
  kInReport = 2u,
  /// Reported at the top of `parameters` although a RecognitionOptions member
  /// (tau_min_agreeing, which predates the report's `recognition` object).
  kReportAtTop = 4u,
  /// Reported in `parameters.recognition` although a RecoverOptions member
  /// (plain_check_on_noisy_input, which tunes recognition).
  kReportInRecognition = 8u,
  /// recover_sharp_edges() refuses a value outside the range (InvalidInput naming the
  /// field and the range). The other entries are checked by hand where the library's rule
  /// is not the range (a relation between two options, an automatic value, the nested
  /// structs' own checks, a library bound wider than the batch format's; the option table's
  /// section in docs/recover.md lists them).
  kValidated = 16u,
};

/// How `whet recover` checks a flag's value. FromRange (the default) derives the check
/// from the option's range: >= 0 -> NONNEGATIVE, > 0 (or an integer >= 1) -> POSITIVE,
/// closed finite [a, b] -> CLI::Range(a, b), no bound -> none. The other kinds say what
/// the CLI does where that differs from the range (kept as it was; the table lists them).
struct CliCheck {
  enum class Kind { FromRange, None, Positive, NonNegative, Range, Flag } kind = Kind::FromRange;
  double min = 0.0, max = 0.0;  ///< Kind::Range: the CLI's closed range

  static constexpr CliCheck none() { return {Kind::None}; }
  static constexpr CliCheck positive() { return {Kind::Positive}; }
  static constexpr CliCheck non_negative() { return {Kind::NonNegative}; }
  static constexpr CliCheck range(double a, double b) { return {Kind::Range, a, b}; }
  /// A boolean given as a bare flag (`--plain-check-noisy`, sets true) instead of a value.
  static constexpr CliCheck flag() { return {Kind::Flag}; }
};

/// The upper end of an integer option without a stated maximum (the batch format's limit
/// for counts); the CLI and the schema give no bound there.
inline constexpr double kOptionMaxCount = 1e9;

/// The member an option sets.
using RecoverOptionMember =
    std::variant<double RecoverOptions::*, int RecoverOptions::*, bool RecoverOptions::*,
                 std::size_t RecoverOptions::*, double RecognitionOptions::*,
                 int RecognitionOptions::*, bool RecognitionOptions::*>;

/// One option of RecoverOptions.
struct RecoverOptionSpec {
  std::string_view key{};      ///< JSON key (batch section, report parameters); the member's name
  RecoverOptionMember member;  ///< the member it sets
  OptionRange range;           ///< allowed values (the batch format's check); unused for booleans
  unsigned places = 0;         ///< RecoverOptionPlace bits
  std::string_view flag{};     ///< `whet recover`'s flag ("--sigma-c"); empty = none
  std::string_view help{};     ///< the flag's help text
  CliCheck cli{};              ///< the flag's check
};

/// Every option of the table, in `whet recover --help`'s order for those with a flag.
std::span<const RecoverOptionSpec> recover_option_table();

/// The value kind of an option (from its member's type).
OptionKind option_kind(const RecoverOptionSpec& spec);

/// The CLI check of an entry with a flag: spec.cli, or for CliCheck::Kind::FromRange the one
/// its range gives (see CliCheck); Kind::FromRange again when the range has no CLI form
/// (an open finite end: tests/recover_option_table_test.cpp refuses such an entry).
CliCheck cli_check(const RecoverOptionSpec& spec);

/// Throws InvalidInput "RecoverOptions.KEY must be RANGE, got VALUE" for the first entry
/// with kValidated whose value in `options` is outside its range (recover_sharp_edges()'s
/// check of the table's ranges).
void check_option_ranges(const RecoverOptions& options);

/// True for a member of RecoverOptions::recognition.
bool is_recognition_option(const RecoverOptionSpec& spec);

/// True when `whet recover --report` writes the option in `parameters.recognition`.
bool reported_in_recognition(const RecoverOptionSpec& spec);

namespace detail {
template <class M>
struct member_owner;
template <class T, class C>
struct member_owner<T C::*> {
  using type = C;   ///< the struct holding the member
  using value = T;  ///< the member's type
};
}  // namespace detail

/// Calls f(field) with a reference to the member `spec` names in `options` (double&, int&,
/// bool& or std::size_t&; const for a const `options`) and returns what f returns.
template <class Options, class F>
requires std::is_same_v<std::remove_const_t<Options>, RecoverOptions>
decltype(auto) visit_option(Options& options, const RecoverOptionSpec& spec, F&& f) {
  return std::visit(
      [&](auto member) -> decltype(auto) {
        using Owner = typename detail::member_owner<decltype(member)>::type;
        if constexpr (std::is_same_v<Owner, RecognitionOptions>)
          return f(options.recognition.*member);
        else
          return f(options.*member);
      },
      spec.member);
}

}  // namespace whet
