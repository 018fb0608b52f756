// Reading a yaml-cpp tree with messages a user can act on: every node carries its dotted
// key ("bodies[2].radius") and where it came from ("scenes/a.yaml:7:16" or "--set KEY"),
// maps reject unknown keys with a did-you-mean, and values are checked as they are read.
// Internal to src/scene (the only layer that includes yaml-cpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace crater {

/// The text being read: its name for messages and the nodes that --set wrote into it.
struct SceneSource {
  std::string file;  ///< stands in for the file name in messages
  std::vector<std::pair<YAML::Node, std::string>> overrides;  ///< node, the KEY of its --set

  /// The --set KEY that wrote `node`, or empty.
  std::string overrideKeyOf(const YAML::Node& node) const;
  /// "FILE:LINE:COL" (1-based) for a mark, or empty for a null mark.
  std::string at(const YAML::Mark& mark) const;
};

/// An interval a number must lie in; infinite ends mean unbounded.
struct Bound {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Bound any() { return {}; }
  static Bound positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Bound nonNegative() {
    return {0.0, std::numeric_limits<double>::infinity(), false, false};
  }
  /// (0, 1]: restitution, fractions of a step or of a radius.
  static Bound unitOpenClosed() { return {0.0, 1.0, true, false}; }
  static Bound unitClosed() { return {0.0, 1.0, false, false}; }

  bool contains(double value) const;
  /// "> 0", ">= 0", "in (0, 1]", or empty when unbounded.
  std::string describe() const;
};

/// One node of the tree, with its dotted key and origin.
class NodeRef {
 public:
  /// The root of a scene text.
  NodeRef(const YAML::Node& node, const SceneSource& source);

  const YAML::Node& node() const { return node_; }
  const std::string& key() const { return key_; }
  /// "FILE:LINE:COL" or "--set KEY".
  const std::string& where() const { return where_; }
  bool fromOverride() const { return where_.starts_with("--set "); }

  /// The value under map key `key_node`; its key reads "parent.name".
  NodeRef child(const YAML::Node& key_node, const YAML::Node& value) const;
  /// Entry `index` of a list; its key reads "parent[index]".
  NodeRef element(std::size_t index, const YAML::Node& value) const;
  /// Where the map entry `key_node: value` of this map is, for messages about the key.
  std::string whereOfKey(const YAML::Node& key_node, const YAML::Node& value) const;

  /// Throws InputError "WHERE: KEY: what".
  [[noreturn]] void fail(const std::string& what) const;
  /// Throws InputError "WHERE: what" (for messages that name keys themselves).
  [[noreturn]] void failHere(const std::string& what) const;

  /// "a map", "a list", "nothing" or "'text'": what was given, for messages.
  std::string given() const;

 private:
  NodeRef(YAML::Node node, std::string key, std::string where, const SceneSource* source);
  std::string whereOf(const YAML::Node& value, const YAML::Mark& fallback) const;

  YAML::Node node_;
  std::string key_;
  std::string where_;
  const SceneSource* source_;
};

/// The allowed keys of a map, or the allowed names of a choice, in the order an error
/// message lists them.
using Keys = std::vector<std::string_view>;

/// A map whose keys are checked against the allowed ones on construction (unknown and
/// duplicate keys are errors); a null node reads as an empty map (section with defaults).
class MapReader {
 public:
  MapReader(const NodeRef& ref, std::vector<std::string_view> allowed);

  const NodeRef& self() const { return self_; }
  bool has(std::string_view key) const;
  std::optional<NodeRef> get(std::string_view key) const;

  // Each reads `key` into `out` when present and leaves the default otherwise.
  void number(std::string_view key, double& out, Bound bound = Bound::any()) const;
  void optionalNumber(std::string_view key, std::optional<double>& out,
                      Bound bound = Bound::any()) const;
  void integer(std::string_view key, std::int64_t& out, std::int64_t lo, std::int64_t hi) const;
  void flag(std::string_view key, bool& out) const;
  void choice(std::string_view key, std::string& out,
              const std::vector<std::string_view>& allowed) const;
  void vector2(std::string_view key, std::array<double, 2>& out) const;

 private:
  /// Calls read(ref) when `key` is present; a yaml-cpp exception inside (BadConversion names
  /// no key) becomes an InputError that names it.
  template <class Read>
  void guarded(std::string_view key, Read&& read) const {
    const auto ref = get(key);
    if (!ref) return;
    try {
      read(*ref);
    } catch (const YAML::Exception& e) {
      ref->fail("cannot read this value: " + e.msg);
    }
  }

  NodeRef self_;
  std::vector<std::pair<std::string, NodeRef>> entries_;
};

double readNumber(const NodeRef& ref, Bound bound = Bound::any());
std::int64_t readInteger(const NodeRef& ref, std::int64_t lo, std::int64_t hi);
std::uint64_t readUnsigned(const NodeRef& ref);
bool readFlag(const NodeRef& ref);
/// A plain string (a scalar of any spelling).
std::string readText(const NodeRef& ref);
/// One of `allowed`, with a did-you-mean when it is not.
std::string readChoice(const NodeRef& ref, const std::vector<std::string_view>& allowed);
/// [x, y] of two finite numbers.
std::array<double, 2> readVector2(const NodeRef& ref);
std::vector<double> readNumberList(const NodeRef& ref, Bound bound);
/// The entries of a list (null reads as an empty list); `what` describes one entry.
std::vector<NodeRef> readList(const NodeRef& ref, std::string_view what);

}  // namespace crater
