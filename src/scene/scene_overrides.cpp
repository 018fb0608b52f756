#include "scene/scene_overrides.hpp"

#include <optional>

#include "core/errors.hpp"
#include "scene/number_text.hpp"

namespace crater {

namespace {

/// One step of a KEY path: a map key, or a list index written ".0" or "[0]".
struct PathStep {
  std::string name;
  bool bracketed = false;  ///< written [i]: must index a list
};

[[noreturn]] void failSet(const std::string& key, const std::string& what) {
  throw InputError("--set " + key + ": " + what);
}

std::vector<PathStep> splitKey(const std::string& key) {
  std::vector<PathStep> steps;
  std::string current;
  bool after_bracket = false;
  auto finish = [&](bool allow_empty) {
    if (current.empty() && !allow_empty) {
      failSet(key,
              "empty part in the key; write a dotted path such as projectile.velocity or "
              "bodies[0].vx");
    }
    if (!current.empty()) steps.push_back({current, false});
    current.clear();
  };
  for (std::size_t i = 0; i < key.size(); ++i) {
    const char c = key[i];
    if (c == '.') {
      finish(after_bracket);
      after_bracket = false;
    } else if (c == '[') {
      finish(after_bracket);
      const std::size_t close = key.find(']', i);
      const std::string index = close == std::string::npos ? "" : key.substr(i + 1, close - i - 1);
      if (index.empty() || index.find_first_not_of("0123456789") != std::string::npos) {
        failSet(key, "a [ in the key must hold a list index, as in bodies[0].vx");
      }
      steps.push_back({index, true});
      i = close;
      after_bracket = true;
    } else {
      if (after_bracket) failSet(key, "expected '.' or '[' after ']' in the key");
      current += c;
    }
  }
  finish(after_bracket);
  return steps;
}

std::optional<std::size_t> indexOf(const PathStep& step) {
  if (step.name.empty() || step.name.find_first_not_of("0123456789") != std::string::npos) {
    return std::nullopt;
  }
  return parseUnsigned(step.name);
}

/// The value under `name` in map `node`, if there is one.
std::optional<YAML::Node> findInMap(YAML::Node& node, const std::string& name) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == name) return it->second;
  }
  return std::nullopt;
}

/// Entry `step` of list `node`, which `path` names in messages.
std::size_t listIndex(const YAML::Node& node, const PathStep& step, const std::string& key,
                      const std::string& path) {
  const auto index = indexOf(step);
  if (!index) {
    failSet(key, path + " is a list of " + std::to_string(node.size()) +
                     " entries; address one by index, as in " + path + "[0]." + step.name);
  }
  if (*index >= node.size()) {
    failSet(key,
            path + " has " + std::to_string(node.size()) +
                (node.size() == 1 ? " entry" : " entries") +
                (node.size() > 0 ? " (indices 0 to " + std::to_string(node.size() - 1) + ")" : "") +
                ", so there is no entry " + step.name);
  }
  return *index;
}

/// VALUE written as YAML's null (`null`, `Null`, `NULL`, `~`): the option removes KEY. An
/// empty VALUE is not one: it stays a value, which a number then refuses ("got nothing").
bool isNullText(const std::string& text) {
  return text == "null" || text == "Null" || text == "NULL" || text == "~";
}

void applyOne(YAML::Node& root, const std::string& option, SceneSource& source) {
  const std::size_t equals = option.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw InputError("--set " + option + ": expected KEY=VALUE, as in --set time.end=0.02");
  }
  const std::string key = option.substr(0, equals);
  const bool remove = isNullText(option.substr(equals + 1));
  YAML::Node value;
  try {
    value = YAML::Load(option.substr(equals + 1));
  } catch (const YAML::ParserException& e) {
    failSet(key, "cannot read VALUE '" + option.substr(equals + 1) + "' as YAML: " + e.msg);
  }
  const std::vector<PathStep> steps = splitKey(key);
  YAML::Node node = root;
  std::string path;  // the part of the key walked so far, as messages write keys
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const PathStep& step = steps[s];
    const bool last = s + 1 == steps.size();
    if (node.IsSequence()) {
      const std::size_t index = listIndex(node, step, key, path);
      path += "[" + step.name + "]";
      if (last) {
        node[index] = value;
        break;
      }
      node.reset(node[index]);
    } else {
      if (step.bracketed) {
        // projectile[0].x on a single projectile map: the map is entry 0 of a list of one.
        if (node.IsMap() && step.name == "0" && !last) continue;
        failSet(key, path + " is not a list, so [" + step.name + "] names nothing");
      }
      if (node.IsScalar()) {
        // A list entry that is a single value ("- 0.01"): no keys to set inside it.
        failSet(key, path + " is a single value ('" + node.Scalar() + "'), so it has no key '" +
                         step.name + "'");
      }
      path += (path.empty() ? "" : ".") + step.name;
      if (last && remove) {
        node.remove(step.name);
        return;
      }
      if (last) {
        node[step.name] = value;
        break;
      }
      std::optional<YAML::Node> child = findInMap(node, step.name);
      if (remove && (!child || child->IsNull())) return;  // nothing there to remove
      if (!child || child->IsNull()) {
        // A missing section is created, so the override turns it on (output.frames...).
        YAML::Node created(YAML::NodeType::Map);
        node[step.name] = created;
        source.overrides.emplace_back(created, key);
        child = created;
      } else if (child->IsScalar()) {
        failSet(key, path + " is a single value ('" + child->Scalar() + "'), so it has no key '" +
                         steps[s + 1].name + "'");
      }
      node.reset(*child);
    }
  }
  source.overrides.emplace_back(value, key);
}

}  // namespace

void applyOverrides(YAML::Node& root, const std::vector<std::string>& overrides,
                    SceneSource& source) {
  for (const std::string& option : overrides) applyOne(root, option, source);
}

}  // namespace crater
