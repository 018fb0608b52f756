#include "scene/yaml_node_reader.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "scene/did_you_mean.hpp"
#include "scene/number_text.hpp"

namespace crater {

std::string SceneSource::overrideKeyOf(const YAML::Node& node) const {
  // Later --set options win, so search from the back.
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
    if (it->first.is(node)) return it->second;
  }
  return {};
}

std::string SceneSource::at(const YAML::Mark& mark) const {
  if (mark.is_null()) return {};
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

bool Bound::contains(double value) const {
  const bool above = lo_open ? value > lo : value >= lo;
  const bool below = hi_open ? value < hi : value <= hi;
  return above && below;
}

std::string Bound::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return (lo_open ? "> " : ">= ") + formatNumber(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + formatNumber(hi);
  return {};
}

NodeRef::NodeRef(const YAML::Node& node, const SceneSource& source)
    : node_(node), where_(source.at(node.Mark())), source_(&source) {
  if (where_.empty()) where_ = source.file + ":1:1";
}

NodeRef::NodeRef(YAML::Node node, std::string key, std::string where, const SceneSource* source)
    : node_(std::move(node)), key_(std::move(key)), where_(std::move(where)), source_(source) {}

std::string NodeRef::whereOf(const YAML::Node& value, const YAML::Mark& fallback) const {
  const std::string override_key = source_->overrideKeyOf(value);
  if (!override_key.empty()) return "--set " + override_key;
  if (fromOverride()) return where_;
  // yaml-cpp marks an implicit null (a key with nothing after it) at the next token, so
  // point at the key instead.
  const YAML::Mark mark = value.IsNull() || value.Mark().is_null() ? fallback : value.Mark();
  const std::string at = source_->at(mark);
  return at.empty() ? where_ : at;
}

NodeRef NodeRef::child(const YAML::Node& key_node, const YAML::Node& value) const {
  const std::string name = key_node.IsScalar() ? key_node.Scalar() : std::string("?");
  return NodeRef(value, key_.empty() ? name : key_ + "." + name, whereOf(value, key_node.Mark()),
                 source_);
}

NodeRef NodeRef::element(std::size_t index, const YAML::Node& value) const {
  return NodeRef(value, key_ + "[" + std::to_string(index) + "]",
                 whereOf(value, YAML::Mark::null_mark()), source_);
}

std::string NodeRef::whereOfKey(const YAML::Node& key_node, const YAML::Node& value) const {
  const std::string override_key = source_->overrideKeyOf(value);
  if (!override_key.empty()) return "--set " + override_key;
  if (fromOverride()) return where_;
  const std::string at = source_->at(key_node.Mark());
  return at.empty() ? where_ : at;
}

void NodeRef::fail(const std::string& what) const {
  throw InputError(where_ + ": " + (key_.empty() ? std::string() : key_ + ": ") + what);
}

void NodeRef::failHere(const std::string& what) const { throw InputError(where_ + ": " + what); }

std::string NodeRef::given() const {
  switch (node_.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node_.size()) +
             (node_.size() == 1 ? " entry" : " entries");
    case YAML::NodeType::Scalar:
      return "'" + node_.Scalar() + "'";
    default:
      return "nothing";
  }
}

MapReader::MapReader(const NodeRef& ref, std::vector<std::string_view> allowed) : self_(ref) {
  const YAML::Node& node = ref.node();
  if (node.IsNull()) return;
  const std::string scope = ref.key().empty() ? "" : ref.key() + ".";
  const std::string allowed_text =
      (ref.key().empty() ? "allowed: " : "allowed in " + ref.key() + ": ") + joinNames(allowed);
  if (!node.IsMap())
    ref.fail("must be a map of keys (" + joinNames(allowed) + "), got " + ref.given());
  for (auto it = node.begin(); it != node.end(); ++it) {
    // By value: yaml-cpp's it-> yields a temporary proxy, so a reference would dangle.
    const YAML::Node key_node = it->first;
    const YAML::Node value = it->second;
    const std::string where = ref.whereOfKey(key_node, value);
    if (!key_node.IsScalar()) {
      throw InputError(where + ": " + scope + "?: keys must be plain names; " + allowed_text);
    }
    const std::string& name = key_node.Scalar();
    bool known = false;
    for (const std::string_view a : allowed) known = known || a == name;
    if (!known) {
      const auto suggestion = closestMatch(name, allowed);
      throw InputError(where + ": unknown key '" + scope + name + "'" +
                       (suggestion ? " (did you mean '" + scope + *suggestion + "'?)" : "") + "; " +
                       allowed_text);
    }
    for (const auto& [seen, seen_ref] : entries_) {
      if (seen == name) {
        throw InputError(where + ": duplicate key '" + scope + name + "' (first given at " +
                         seen_ref.where() + "); give each key once");
      }
    }
    entries_.emplace_back(name, ref.child(key_node, value));
  }
}

bool MapReader::has(std::string_view key) const { return get(key).has_value(); }

std::optional<NodeRef> MapReader::get(std::string_view key) const {
  for (const auto& [name, ref] : entries_) {
    if (name == key) return ref;
  }
  return std::nullopt;
}

void MapReader::number(std::string_view key, double& out, Bound bound) const {
  guarded(key, [&](const NodeRef& ref) { out = readNumber(ref, bound); });
}

void MapReader::optionalNumber(std::string_view key, std::optional<double>& out,
                               Bound bound) const {
  guarded(key, [&](const NodeRef& ref) { out = readNumber(ref, bound); });
}

void MapReader::integer(std::string_view key, std::int64_t& out, std::int64_t lo,
                        std::int64_t hi) const {
  guarded(key, [&](const NodeRef& ref) { out = readInteger(ref, lo, hi); });
}

void MapReader::flag(std::string_view key, bool& out) const {
  guarded(key, [&](const NodeRef& ref) { out = readFlag(ref); });
}

void MapReader::choice(std::string_view key, std::string& out,
                       const std::vector<std::string_view>& allowed) const {
  guarded(key, [&](const NodeRef& ref) { out = readChoice(ref, allowed); });
}

void MapReader::vector2(std::string_view key, std::array<double, 2>& out) const {
  guarded(key, [&](const NodeRef& ref) { out = readVector2(ref); });
}

namespace {

/// The scalar text of a number, or a failure naming what was expected.
std::string numberText(const NodeRef& ref, const std::string& expected) {
  const YAML::Node& node = ref.node();
  if (!node.IsScalar()) ref.fail(expected + ", got " + ref.given());
  // yaml-cpp tags quoted scalars "!" and plain ones "?": "1.5" in quotes is a string.
  if (node.Tag() == "!") {
    ref.fail(expected + ", got the quoted string \"" + node.Scalar() +
             "\" (write numbers without quotes)");
  }
  return node.Scalar();
}

}  // namespace

double readNumber(const NodeRef& ref, Bound bound) {
  const std::string range = bound.describe();
  const std::string expected = "must be a number" + (range.empty() ? "" : " " + range);
  const std::string text = numberText(ref, expected);
  const auto value = parseNumber(text);
  if (!value && isOutOfDoubleRange(text)) {
    ref.fail(expected + " that a double holds (magnitude below 1.8e308, and 0 or above "
             "2.2e-308), got " + text);
  }
  if (!value) ref.fail(expected + ", got '" + text + "'");
  if (!std::isfinite(*value)) {
    ref.fail("must be a finite number" + (range.empty() ? "" : " " + range) + ", got " + text);
  }
  if (!bound.contains(*value)) ref.fail("must be " + range + ", got " + text);
  return *value;
}

std::int64_t readInteger(const NodeRef& ref, std::int64_t lo, std::int64_t hi) {
  const std::string expected =
      "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const std::string text = numberText(ref, expected);
  const auto value = parseInteger(text);
  if (!value || *value < lo || *value > hi) ref.fail(expected + ", got " + text);
  return *value;
}

std::uint64_t readUnsigned(const NodeRef& ref) {
  const std::string expected = "must be an integer >= 0 (at most 18446744073709551615)";
  const std::string text = numberText(ref, expected);
  const auto value = parseUnsigned(text);
  if (!value) ref.fail(expected + ", got " + text);
  return *value;
}

bool readFlag(const NodeRef& ref) {
  bool value = false;
  if (!ref.node().IsScalar() || !YAML::convert<bool>::decode(ref.node(), value)) {
    ref.fail("must be true or false, got " + ref.given());
  }
  return value;
}

std::string readText(const NodeRef& ref) {
  if (!ref.node().IsScalar()) ref.fail("must be a string, got " + ref.given());
  return ref.node().Scalar();
}

std::string readChoice(const NodeRef& ref, const std::vector<std::string_view>& allowed) {
  const std::string expected = "must be one of " + joinNames(allowed, " | ");
  if (!ref.node().IsScalar()) ref.fail(expected + ", got " + ref.given());
  const std::string& text = ref.node().Scalar();
  for (const std::string_view a : allowed) {
    if (a == text) return text;
  }
  const auto suggestion = closestMatch(text, allowed);
  ref.fail(expected + ", got '" + text + "'" +
           (suggestion ? " (did you mean '" + *suggestion + "'?)" : ""));
}

std::array<double, 2> readVector2(const NodeRef& ref) {
  const YAML::Node& node = ref.node();
  if (!node.IsSequence() || node.size() != 2) {
    ref.fail("must be a list of two numbers [x, y], got " + ref.given());
  }
  return {readNumber(ref.element(0, node[0])), readNumber(ref.element(1, node[1]))};
}

std::vector<double> readNumberList(const NodeRef& ref, Bound bound) {
  const std::string range = bound.describe();
  if (!ref.node().IsSequence()) {
    ref.fail("must be a list of numbers" + (range.empty() ? "" : " " + range) + ", got " +
             ref.given());
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < ref.node().size(); ++i) {
    values.push_back(readNumber(ref.element(i, ref.node()[i]), bound));
  }
  return values;
}

std::vector<NodeRef> readList(const NodeRef& ref, std::string_view what) {
  const YAML::Node& node = ref.node();
  if (node.IsNull()) return {};
  if (!node.IsSequence())
    ref.fail("must be a list of " + std::string(what) + ", got " + ref.given());
  std::vector<NodeRef> entries;
  for (std::size_t i = 0; i < node.size(); ++i) entries.push_back(ref.element(i, node[i]));
  return entries;
}

}  // namespace crater
