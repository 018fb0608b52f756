// Reading a scene setting that is an enum (scene_choices.hpp) from its name. Internal to
// src/scene.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scene/scene_choices.hpp"
#include "scene/yaml_node_reader.hpp"

namespace crater {

/// map.choice for a setting that is an enum: the names of ChoiceNames<E>, in their order,
/// are the allowed ones (and the error message lists them so); `out` keeps its default
/// when the key is absent.
template <class E>
void enumChoice(const MapReader& map, std::string_view key, E& out) {
  static const Keys names = [] {
    Keys all;
    for (const ChoiceName<E>& c : ChoiceNames<E>::kNames) all.push_back(c.name);
    return all;
  }();
  std::string text(nameOf(out));
  map.choice(key, text, names);
  out = *choiceNamed<E>(text);
}

}  // namespace crater
