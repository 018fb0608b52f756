#include "scene/sweep_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "scene/did_you_mean.hpp"
#include "scene/number_text.hpp"
#include "scene/yaml_node_reader.hpp"

namespace crater {
namespace {

const std::vector<std::string_view> kSweepKeys = {"name", "scene", "set", "vary", "plot"};
const std::vector<std::string_view> kAxisKeys = {"key", "keys", "column", "values", "range",
                                                 "template", "labels"};
const std::vector<std::string_view> kRangeKeys = {"from", "to", "step"};
const std::vector<std::string_view> kPlotKeys = {"kind", "x", "group", "ensemble"};
constexpr std::size_t kMaxAxisValues = 10000;

/// The --set VALUE text of a node: a scalar as written, a list or map in YAML flow style.
std::string valueText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

/// A name that is safe in a folder name and a CSV cell: letters, digits, '-', '_', '.', '+'.
bool plainName(const std::string& text) {
  if (text.empty() || text.size() > 64) return false;
  for (const char c : text) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ||
          c == '+')) {
      return false;
    }
  }
  return true;
}

/// from, from + step, ... up to `to` (inclusive within a millionth of a step).
std::vector<double> rangeValues(const NodeRef& ref) {
  const MapReader map(ref, kRangeKeys);
  for (const char* key : {"from", "to", "step"}) {
    if (!map.has(key)) map.self().fail(std::string("missing '") + key + "'; write {from: .., to: .., step: ..}");
  }
  double from = 0, to = 0, step = 0;
  map.number("from", from);
  map.number("to", to);
  map.number("step", step, Bound::positive());
  if (to < from) map.get("to")->fail("must be >= from (" + formatNumber(from) + ")");
  const double count = std::floor((to - from) / step + 1e-6) + 1;
  if (count > static_cast<double>(kMaxAxisValues)) {
    map.self().fail("gives " + formatApprox(count) + " values; at most " +
                    std::to_string(kMaxAxisValues) + " are allowed");
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) {
    // Each value from its index, so that 0.1 steps do not accumulate rounding.
    const double v = from + static_cast<double>(i) * step;
    values.push_back(std::abs(v) < 1e-12 * std::abs(step) ? 0.0 : v);
  }
  return values;
}

/// A number as short text for a label: up to 10 significant digits ("0.008", "65", "-500").
std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

SweepAxisDef readAxis(const NodeRef& ref) {
  const MapReader map(ref, kAxisKeys);
  SweepAxisDef axis;
  axis.where = ref.where();
  const auto key = map.get("key");
  const auto keys = map.get("keys");
  if (key.has_value() == keys.has_value()) {
    map.self().fail("give exactly one of 'key' (the dotted scene key to vary, as in --set KEY=VALUE) "
                    "or 'keys' (a list of keys that change together)");
  }
  if (key) {
    axis.keys.push_back(readText(*key));
  } else {
    for (const NodeRef& entry : readList(*keys, "dotted scene keys")) axis.keys.push_back(readText(entry));
    if (axis.keys.empty()) keys->fail("must list at least one key");
  }
  for (const std::string& k : axis.keys) {
    if (k.empty() || k.find('=') != std::string::npos) {
      (key ? *key : *keys).fail("must be a dotted scene key such as projectile.diameter, got '" + k + "'");
    }
  }
  axis.column = axis.keys.front();
  if (const auto column = map.get("column")) axis.column = readText(*column);
  if (!plainName(axis.column)) {
    map.self().fail("column '" + axis.column +
                    "' must be letters, digits, '-', '_', '.', '+' (at most 64); set 'column'");
  }
  const auto values = map.get("values");
  const auto range = map.get("range");
  if (values.has_value() == range.has_value()) {
    map.self().fail("give exactly one of 'values' (a list) or 'range' ({from, to, step})");
  }
  bool all_scalars = true;
  std::vector<std::string> labels;
  if (values) {
    for (const NodeRef& entry : readList(*values, "values")) {
      if (entry.node().IsNull()) entry.fail("an empty value; give the YAML value of the key");
      if (axis.keys.size() == 1) {
        if (!entry.node().IsScalar()) all_scalars = false;
        axis.values.push_back({valueText(entry.node())});
        labels.push_back(axis.values.back().front());
        continue;
      }
      // Several keys: each entry is a list of one value per key; it is labelled by the first.
      if (!entry.node().IsSequence() || entry.node().size() != axis.keys.size()) {
        entry.fail("must be a list of " + std::to_string(axis.keys.size()) + " values, one per key in 'keys'");
      }
      std::vector<std::string> texts;
      for (const YAML::Node& v : entry.node()) texts.push_back(valueText(v));
      if (!entry.node()[0].IsScalar()) all_scalars = false;
      labels.push_back(texts.front());
      axis.values.push_back(std::move(texts));
    }
    if (axis.values.size() > kMaxAxisValues) values->fail("too many values (at most 10000)");
  } else {
    if (axis.keys.size() != 1) range->fail("a range needs a single 'key'; give 'values' for 'keys'");
    for (double v : rangeValues(*range)) {
      axis.values.push_back({shortNumber(v)});
      labels.push_back(shortNumber(v));
    }
  }
  if (axis.values.empty()) map.self().fail("no values to sweep");
  if (const auto templ = map.get("template")) {
    if (axis.keys.size() != 1) templ->fail("a template needs a single 'key'");
    const std::string text = readText(*templ);
    const std::size_t at = text.find("{}");
    if (at == std::string::npos) templ->fail("must contain {} where each value goes, as in \"[0, -{}]\"");
    for (auto& v : axis.values) v.front() = text.substr(0, at) + v.front() + text.substr(at + 2);
  }
  if (const auto given = map.get("labels")) {
    labels.clear();
    for (const NodeRef& entry : readList(*given, "labels")) labels.push_back(readText(entry));
    if (labels.size() != axis.values.size()) {
      given->fail("must have one label per value (" + std::to_string(axis.values.size()) +
                  "), got " + std::to_string(labels.size()));
    }
  } else if (!all_scalars) {
    map.self().fail("'labels' is required when the values are lists or maps (one short name each)");
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!plainName(labels[i])) {
      map.self().fail("label '" + labels[i] +
                      "' must be letters, digits, '-', '_', '.', '+' (it names run folders); "
                      "give 'labels'");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (labels[j] == labels[i]) map.self().fail("label '" + labels[i] + "' appears twice");
    }
  }
  axis.labels = labels;
  return axis;
}

SweepDef readSweepTree(const NodeRef& root, const std::string& base_dir) {
  SweepDef def;
  const MapReader map(root, kSweepKeys);
  if (const auto name = map.get("name")) {
    def.name = readText(*name);
    if (!plainName(def.name)) name->fail("must be letters, digits, '-', '_', '.', '+', got " + name->given());
  }
  const auto scene = map.get("scene");
  if (!scene) map.self().failHere("missing key 'scene' (the base scene file, relative to this file)");
  const std::filesystem::path scene_path = readText(*scene);
  def.scene = (scene_path.is_absolute() ? scene_path : std::filesystem::path(base_dir) / scene_path)
                  .lexically_normal()
                  .string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(def.scene, error)) {
    scene->fail("no such scene file: " + def.scene);
  }
  if (const auto sets = map.get("set")) {
    if (!sets->node().IsMap()) sets->fail("must be a map of KEY: VALUE, got " + sets->given());
    for (auto it = sets->node().begin(); it != sets->node().end(); ++it) {
      def.sets.push_back(it->first.Scalar() + "=" + valueText(it->second));
      def.set_where.push_back(sets->whereOfKey(it->first, it->second));
    }
  }
  const auto vary = map.get("vary");
  if (!vary) map.self().failHere("missing key 'vary' (a list of {key, values | range})");
  for (const NodeRef& entry : readList(*vary, "axis maps {key: .., values: [..]}")) {
    SweepAxisDef axis = readAxis(entry);
    for (const SweepAxisDef& other : def.axes) {
      for (const std::string& k : axis.keys) {
        if (std::find(other.keys.begin(), other.keys.end(), k) != other.keys.end()) {
          entry.fail("key '" + k + "' is swept twice");
        }
      }
      if (other.column == axis.column) entry.fail("column '" + axis.column + "' is used twice");
    }
    def.axes.push_back(std::move(axis));
  }
  if (def.axes.empty()) vary->fail("must list at least one axis");
  if (const auto plot = map.get("plot")) {
    const MapReader p(*plot, kPlotKeys);
    p.choice("kind", def.plot.kind, {"generic", "penetration", "spin", "convergence", "none"});
    for (const auto& [key, out] : {std::pair{"x", &def.plot.x}, std::pair{"group", &def.plot.group},
                                   std::pair{"ensemble", &def.plot.ensemble}}) {
      const auto ref = p.get(key);
      if (!ref) continue;
      *out = readText(*ref);
      bool known = false;
      std::vector<std::string_view> columns;
      for (const SweepAxisDef& axis : def.axes) {
        known = known || axis.column == *out;
        columns.push_back(axis.column);
      }
      if (!known) ref->fail("must be one of the swept columns (" + joinNames(columns) + "), got " + ref->given());
    }
  }
  return def;
}

}  // namespace

SweepDef parseSweep(const std::string& yaml_text, const std::string& name_for_errors,
                    const std::string& base_dir) {
  SceneSource source{name_for_errors, {}};
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source.at(e.mark) + ": YAML syntax error: " + e.msg);
  }
  if (!root.IsDefined() || !root.IsMap()) {
    throw InputError(name_for_errors + ":1:1: a sweep file must be a map with keys " + joinNames(kSweepKeys));
  }
  try {
    SweepDef def = readSweepTree(NodeRef(root, source), base_dir);
    def.source_path = name_for_errors;
    return def;
  } catch (const YAML::Exception& e) {
    const std::string at = source.at(e.mark);
    throw InputError((at.empty() ? name_for_errors : at) + ": cannot read the sweep: " + e.msg);
  }
}

SweepDef readSweep(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw InputError(path + ": no such sweep file");
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  if (!file && !file.eof()) throw InputError(path + ": cannot read the sweep file");
  return parseSweep(text.str(), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace crater
