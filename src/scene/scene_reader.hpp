// The scene layer's public API: a YAML scene file in, a validated SceneDef out, and the
// resolved scene written back as YAML (a run's scene.yaml). Keys: docs/scene-keys.md.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_def.hpp"

namespace crater {

/// Reads and validates a scene file; `overrides` are "dotted.key=VALUE" strings from --set
/// (VALUE parsed as YAML), applied to the YAML tree before validation. Throws InputError
/// (core/errors.hpp) with a message a user can act on: "FILE:LINE:COL: key: what is allowed,
/// got what was given" (or "--set KEY: ..." for a value that came from --set).
SceneDef readScene(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from text (tests); `name_for_errors` stands in for the file name in messages and
/// becomes the scene's source_path.
SceneDef parseScene(const std::string& yaml_text, const std::string& name_for_errors,
                    const std::vector<std::string>& overrides = {});

/// The scene as run, every default filled in, as YAML text that parseScene reads back to an
/// equal SceneDef. Unset optionals are left out (time.dt is written "auto"); so are walls
/// without a domain, an absent bed, and absent frames and movie.
std::string writeScene(const SceneDef& scene);

}  // namespace crater
