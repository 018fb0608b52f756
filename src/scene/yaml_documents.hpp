// Loading the one YAML document of a scene text without yaml-cpp's LoadAll, which loops
// forever (and grows without bound) on a text that starts with a stray ',' (yaml-cpp 0.7:
// the parser hands back an empty document without consuming the token). Internal to
// src/scene.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace crater {

struct SceneSource;

/// The root node of `text` (a null node for an empty text). Throws InputError "FILE:LINE:COL:
/// YAML syntax error: ..." for a syntax error or a token the parser cannot start a document
/// with, and "... a scene is one YAML document, got N" for a text of several documents.
YAML::Node loadSingleDocument(const std::string& text, const SceneSource& source);

}  // namespace crater
