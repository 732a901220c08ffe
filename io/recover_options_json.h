#pragma once
// RecoverOptions as JSON, derived from its option table (recover/recover_option_table.h):
// the batch format's `recover` section read into RecoverOptions (`whet batch`), and the
// options as `whet recover --report` writes them in `parameters`.
#include <nlohmann/json.hpp>

#include "recover/recover_sharp_edges.h"

namespace whet {

/// The options a batch job's `recover` section sets, over the defaults: every table entry
/// with kInBatch (a RecognitionOptions one from the section's `recognition` object) and
/// `post_filter` ("automatic", "always", "never"). Pre-condition: the section passed
/// check_batch_options() (io/batch_format.h); a wrong type throws nlohmann::json's error.
/// The threads are not set (the runner's).
RecoverOptions recover_options_from_json(const nlohmann::json& section);

/// The table entries with kInReport as a JSON object, `recognition` an object within it
/// (RecoverOptionSpec: reported_in_recognition()). The values are the members' as they are:
/// `whet recover --report` then replaces the automatic ones by what they stand for
/// (keel_collapse_rel, edge_ring_passes, boundary_hold_rings) and adds what is not an
/// option of the table (post_filter, mean_edge, sigma_c, sigma_s).
nlohmann::json recover_options_json(const RecoverOptions& options);

}  // namespace whet
