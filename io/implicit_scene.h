#pragma once
// JSON <-> implicit (CSG) scene: the `ground_truth.implicit` object of a scene file
// (io/scene.h keeps it as JSON). Syntax: docs/implicit-format.md.
#include <string>

#include <nlohmann/json.hpp>

#include "kernel/implicit.h"

namespace whet {

/// Parses an implicit description
///   {"materials": [{"material": NAME, "solid": NODE}, ...]}   (priority order)
/// where NODE is {"type": "box"|"sphere"|"cylinder"|"torus"|"half_space"|"extrusion"|
/// "revolution"|"union"|"intersection"|"difference", ...fields..., "transform": {...}}.
/// `pointer` is the JSON pointer of `json` in its document (e.g.
/// "/ground_truth/implicit"); every error is an InvalidInput whose message starts with
/// the JSON pointer of the offending value: unknown keys, missing keys, wrong types
/// ("expected a number, got string"), bad values (radius <= 0, min >= max, ...).
ImplicitScene parse_implicit_scene(const nlohmann::json& json, const std::string& pointer = "");

/// Parses one NODE (see parse_implicit_scene).
Solid parse_implicit_solid(const nlohmann::json& json, const std::string& pointer);

/// The JSON of a scene / solid; parse_implicit_scene(implicit_scene_to_json(s))
/// evaluates like s (transforms are written as scale, axis-angle rotation, translation).
nlohmann::json implicit_scene_to_json(const ImplicitScene& scene);
nlohmann::json implicit_solid_to_json(const Solid& solid);

}  // namespace whet
