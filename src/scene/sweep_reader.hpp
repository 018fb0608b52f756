// Reads a sweep file (docs/sweeps.md) with the scene reader's messages:
// "FILE:LINE:COL: key: what is allowed, got what was given".
#pragma once

#include <string>

#include "scene/sweep_def.hpp"

namespace crater {

/// Reads and checks a sweep file; the base scene path is resolved relative to the sweep
/// file's folder. Throws InputError. The scene itself is read later, once per run.
SweepDef readSweep(const std::string& path);

/// Same, from text (tests); `name_for_errors` stands in for the file name, `base_dir` is
/// where a relative scene path is resolved.
SweepDef parseSweep(const std::string& yaml_text, const std::string& name_for_errors,
                    const std::string& base_dir);

}  // namespace crater
