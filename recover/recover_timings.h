#pragma once
// Every step time of a recovering run under its report key, in one list (task rt18,
// session 18): the JSON report of `whet recover --report` (`seconds`) and `whet batch`'s
// recover step figures (`seconds`) both write this list, so a time added to
// RecoverTimings is added here once and appears in both. docs/recover.md lists the keys.
#include <utility>
#include <vector>

#include "recover/recover_sharp_edges.h"

namespace whet {

/// (report key, seconds) of every RecoverTimings field, in pipeline order; wall-clock
/// seconds as recover_sharp_edges booked them (summed over scale groups). `final_steps`
/// overlaps the keys of the steps it is made of; `total` is the whole run.
inline std::vector<std::pair<const char*, double>> timing_entries(const RecoverTimings& s) {
  return {{"slivers", s.slivers},         {"recognition", s.recognition},
          {"geometry", s.geometry},       {"relaxation", s.relaxation},
          {"sharpen", s.sharpen},         {"slicing", s.slicing},
          {"collapse", s.collapse},       {"compaction", s.compaction},
          {"untangle", s.untangle},       {"fold_collapse", s.fold_collapse},
          {"final_steps", s.final_steps}, {"post_filter", s.post_filter},
          {"checks", s.checks},           {"total", s.total}};
}

}  // namespace whet
