// RecoverOptions from and to JSON (io/recover_options_json.h), by the option table.
#include "io/recover_options_json.h"

#include <string>
#include <type_traits>

#include "recover/recover_option_table.h"

namespace whet {

RecoverOptions recover_options_from_json(const nlohmann::json& section) {
  RecoverOptions r;
  const nlohmann::json* recognition =
      section.contains("recognition") ? &section.at("recognition") : nullptr;
  for (const RecoverOptionSpec& spec : recover_option_table()) {
    if (!(spec.places & kInBatch)) continue;
    const nlohmann::json* from = is_recognition_option(spec) ? recognition : &section;
    const std::string key(spec.key);
    if (from == nullptr || !from->contains(key)) continue;
    visit_option(r, spec, [&](auto& field) {
      field = from->at(key).get<std::remove_reference_t<decltype(field)>>();
    });
  }
  const std::string pf = section.value("post_filter", std::string("automatic"));
  r.post_filter = pf == "always"  ? PostFilter::Always
                  : pf == "never" ? PostFilter::Never
                                  : PostFilter::Automatic;
  return r;
}

nlohmann::json recover_options_json(const RecoverOptions& options) {
  nlohmann::json j = nlohmann::json::object();
  for (const RecoverOptionSpec& spec : recover_option_table()) {
    if (!(spec.places & kInReport)) continue;
    nlohmann::json& into = reported_in_recognition(spec) ? j["recognition"] : j;
    visit_option(options, spec, [&](const auto& field) { into[std::string(spec.key)] = field; });
  }
  return j;
}

}  // namespace whet
