// Scene text -> SceneDef: load (syntax errors, binary files), apply --set, read every section
// with its own checks, then the cross-field checks. Each section's keys are listed once: here,
// or in the section's own reader (bed_reader.cpp, output_reader.cpp, material_reader.cpp).
#include "scene/scene_reader.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "scene/bed_reader.hpp"
#include "scene/did_you_mean.hpp"
#include "scene/enum_choice.hpp"
#include "scene/material_reader.hpp"
#include "scene/number_text.hpp"
#include "scene/output_reader.hpp"
#include "scene/scene_checks.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/yaml_documents.hpp"
#include "scene/yaml_node_reader.hpp"

namespace crater {

namespace {

const Keys kTopKeys{"name", "thickness",  "gravity", "contact", "materials", "contacts", "domain",
                    "walls", "bed",  "projectile", "bodies",  "time",    "output"};
const Keys kContactKeys{"model",          "kn",       "kt_ratio",     "restitution",
                        "friction",       "friction_cap", "onset_correction",
                        "damping",        "gamma_n",  "gamma_t",
                        "youngs_modulus", "poisson"};
const Keys kDomainKeys{"width", "height"};
const Keys kWallsKeys{"left", "right", "bottom", "top", "friction", "restitution", "kn"};
const Keys kProjectileKeys{"diameter",          "density",           "velocity", "omega",
                           "rotation",          "x",                 "y",        "gap",
                           "stop_speed",        "stop_hold",         "stop_depth_change",
                           "stop_depth_window", "end_at_stop",       "material"};
const Keys kBodyKeys{"x", "y", "radius", "density", "vx", "vy", "omega", "fixed", "rotation", "material"};
const Keys kTimeKeys{"end", "dt", "dt_fraction", "integrator", "max_overlap", "impact_speed"};

/// The run folder is runs/<name>, so the name must be a plain folder name.
void readName(const MapReader& map, std::string& out) {
  const auto ref = map.get("name");
  if (!ref) return;
  const std::string name = readText(*ref);
  bool plain = !name.empty() && name.size() <= 128 && name.front() != '.' && name.front() != '-';
  for (const char c : name) {
    plain =
        plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.');
  }
  if (!plain) {
    ref->fail(
        "must be a folder name of letters, digits, '-', '_' and '.' (not starting with "
        "'.' or '-', at most 128 characters), got " +
        ref->given());
  }
  out = name;
}

/// A key that only one contact model reads is refused under the other, rather than
/// ignored (and dropped when the scene is written back).
void refuseUnusedModelKeys(const MapReader& map, ContactModelKind model) {
  const bool hertz = model == ContactModelKind::kHertz;
  const std::vector<std::string_view> unused =
      hertz ? std::vector<std::string_view>{"kn", "kt_ratio"} : std::vector<std::string_view>{"youngs_modulus", "poisson"};
  for (const std::string_view key : unused) {
    if (!map.has(key)) continue;
    map.get(key)->fail(hertz ? "applies only to contact.model: linear; the Hertz law takes its stiffness from "
                               "contact.youngs_modulus and contact.poisson"
                             : "applies only to contact.model: hertz; add contact.model: hertz or remove contact." +
                                   std::string(key));
  }
}

ContactDef readContact(const NodeRef& ref) {
  ContactDef c;
  const MapReader map(ref, kContactKeys);
  enumChoice(map, "model", c.model);
  refuseUnusedModelKeys(map, c.model);
  map.number("kn", c.kn, Bound::positive());
  map.number("kt_ratio", c.kt_ratio, Bound::positive());
  map.number("restitution", c.restitution, Bound::unitOpenClosed());
  map.number("friction", c.friction, Bound::nonNegative());
  enumChoice(map, "friction_cap", c.friction_cap);
  map.flag("onset_correction", c.onset_correction);
  enumChoice(map, "damping", c.damping);
  map.optionalNumber("gamma_n", c.gamma_n, Bound::nonNegative());
  map.number("gamma_t", c.gamma_t, Bound::nonNegative());
  if (c.damping != DampingKind::kLammps) {
    for (const char* key : {"gamma_n", "gamma_t"}) {
      if (const auto given = map.get(key)) {
        given->fail("applies only with contact.damping: lammps (gran/hooke/history's dashpot per unit "
                    "effective mass); contact.damping is restitution, whose dashpot comes from "
                    "contact.restitution");
      }
    }
  }
  if (c.damping == DampingKind::kLammps && c.model == ContactModelKind::kHertz) {
    map.get("damping")->fail("lammps is gran/hooke/history's linear spring and cannot go with contact.model: "
                             "hertz; allowed with hertz: restitution (the Tsuji dashpot from contact.restitution)");
  }
  if (c.damping == DampingKind::kLammps && !map.has("friction_cap")) c.friction_cap = FrictionCapKind::kTotal;
  if (c.damping == DampingKind::kLammps && c.friction_cap == FrictionCapKind::kElastic) {
    map.get("friction_cap")->fail("must be total with contact.damping: lammps, whose friction is capped by "
                                  "mu |F_n| as gran/hooke/history's (remove the key, or choose damping: restitution)");
  }
  if (c.gamma_t > 0.0 && c.gamma_n && *c.gamma_n == 0.0) {
    map.get("gamma_t")->fail("needs contact.gamma_n > 0: the tangential dashpot is scaled from the "
                             "normal one's (m* gamma_t = m* gamma_n gamma_t / gamma_n)");
  }
  map.number("youngs_modulus", c.youngs_modulus, Bound::positive());
  map.number("poisson", c.poisson, Bound{-1.0, 0.5, true, false});
  return c;
}

DomainDef readDomain(const NodeRef& ref) {
  DomainDef d;
  const MapReader map(ref, kDomainKeys);
  d.present = true;
  map.number("width", d.width, Bound::positive());
  map.number("height", d.height, Bound::positive());
  return d;
}

WallsDef readWalls(const NodeRef& ref) {
  WallsDef w;
  const MapReader map(ref, kWallsKeys);
  map.flag("left", w.left);
  map.flag("right", w.right);
  map.flag("bottom", w.bottom);
  map.flag("top", w.top);
  map.optionalNumber("friction", w.friction, Bound::nonNegative());
  map.optionalNumber("restitution", w.restitution, Bound::unitOpenClosed());
  map.optionalNumber("kn", w.kn, Bound::positive());
  return w;
}

ProjectileDef readProjectile(const NodeRef& ref, std::vector<DiskNodes>& nodes, std::vector<MaterialUse>& uses) {
  ProjectileDef p;
  const MapReader map(ref, kProjectileKeys);
  uses.push_back(readMaterialUse(map, p.material));
  map.number("diameter", p.diameter, Bound::positive());
  map.number("density", p.density, Bound::positive());
  map.vector2("velocity", p.velocity);
  map.number("omega", p.omega);
  enumChoice(map, "rotation", p.rotation);
  map.optionalNumber("x", p.x);
  map.optionalNumber("y", p.y);
  map.number("gap", p.gap, Bound::nonNegative());
  map.number("stop_speed", p.stop_speed, Bound::nonNegative());
  map.number("stop_hold", p.stop_hold, Bound::nonNegative());
  map.number("stop_depth_change", p.stop_depth_change, Bound::nonNegative());
  map.number("stop_depth_window", p.stop_depth_window, Bound::nonNegative());
  map.flag("end_at_stop", p.end_at_stop);
  nodes.push_back({ref, map.get("x"), map.get("y")});
  return p;
}

/// `projectile` is one map or a list of maps.
std::vector<ProjectileDef> readProjectiles(const NodeRef& ref, std::vector<DiskNodes>& nodes,
                                           std::vector<MaterialUse>& uses) {
  if (!ref.node().IsSequence()) return {readProjectile(ref, nodes, uses)};
  std::vector<ProjectileDef> projectiles;
  for (const NodeRef& entry : readList(ref, "projectile maps")) {
    projectiles.push_back(readProjectile(entry, nodes, uses));
  }
  return projectiles;
}

BodyDef readBody(const NodeRef& ref, std::vector<DiskNodes>& nodes, std::vector<MaterialUse>& uses) {
  BodyDef b;
  const MapReader map(ref, kBodyKeys);
  uses.push_back(readMaterialUse(map, b.material));
  for (const char* required : {"x", "y"}) {
    if (!map.has(required)) {
      ref.fail(std::string("missing key '") + required + "': a body needs its centre x and y [m]");
    }
  }
  map.number("x", b.x);
  map.number("y", b.y);
  map.number("radius", b.radius, Bound::positive());
  map.number("density", b.density, Bound::positive());
  map.number("vx", b.vx);
  map.number("vy", b.vy);
  map.number("omega", b.omega);
  map.flag("fixed", b.fixed);
  enumChoice(map, "rotation", b.rotation);
  nodes.push_back({ref, map.get("x"), map.get("y")});
  return b;
}

TimeDef readTime(const NodeRef& ref) {
  TimeDef t;
  const MapReader map(ref, kTimeKeys);
  map.number("end", t.end, Bound::positive());
  if (const auto dt = map.get("dt")) {
    const YAML::Node& node = dt->node();
    const bool is_auto = node.IsScalar() && node.Scalar() == "auto";
    const bool is_number =
        node.IsScalar() && node.Tag() != "!" && parseNumber(node.Scalar()).has_value();
    if (!is_auto && !is_number) dt->fail("must be auto or a number > 0 [s], got " + dt->given());
    if (is_number) t.dt = readNumber(*dt, Bound::positive());
  }
  map.number("dt_fraction", t.dt_fraction, Bound::unitOpenClosed());
  enumChoice(map, "integrator", t.integrator);
  map.number("max_overlap", t.max_overlap, Bound::unitOpenClosed());
  map.optionalNumber("impact_speed", t.impact_speed, Bound::positive());
  return t;
}

/// The keys outside `contact` that one contact model reads: walls.kn (linear), and
/// time.impact_speed (hertz, whose contact time depends on the speed).
void refuseKeysOfTheOtherModel(const SceneDef& scene, const MapReader& top) {
  const bool hertz = scene.contact.model == ContactModelKind::kHertz;
  if (hertz && scene.walls.kn) {
    MapReader(*top.get("walls"), kWallsKeys)
        .get("kn")
        ->fail("applies only to contact.model: linear; under hertz the walls take contact.youngs_modulus "
               "and contact.poisson");
  }
  if (!hertz && scene.time.impact_speed) {
    MapReader(*top.get("time"), kTimeKeys)
        .get("impact_speed")
        ->fail("applies only to contact.model: hertz (a linear contact's time does not depend on the "
               "speed); add contact.model: hertz or remove time.impact_speed");
  }
}

SceneDef readSceneTree(const NodeRef& root) {
  SceneDef scene;
  SceneNodes nodes;
  MaterialNodes material_nodes;
  const MapReader map(root, kTopKeys);
  readName(map, scene.name);
  map.number("thickness", scene.thickness, Bound::positive());
  map.vector2("gravity", scene.gravity);
  if (const auto ref = map.get("contact")) scene.contact = readContact(*ref);
  if (const auto ref = map.get("materials")) scene.materials = readMaterials(*ref, scene.contact);
  if (const auto ref = map.get("contacts")) scene.contacts = readContacts(*ref, scene.contact, scene.materials);
  if (const auto ref = map.get("domain")) scene.domain = readDomain(*ref);
  if (const auto ref = map.get("walls")) scene.walls = readWalls(*ref);
  nodes.walls = map.get("walls");
  if (const auto ref = map.get("bed")) scene.bed = readBed(*ref, material_nodes.bed);
  nodes.bed = map.get("bed");
  if (const auto ref = map.get("projectile")) {
    scene.projectiles = readProjectiles(*ref, nodes.projectiles, material_nodes.projectiles);
  }
  if (const auto ref = map.get("bodies")) {
    for (const NodeRef& entry : readList(*ref, "body maps {x: .., y: .., radius: ..}")) {
      scene.bodies.push_back(readBody(entry, nodes.bodies, material_nodes.bodies));
    }
  }
  if (const auto ref = map.get("time")) scene.time = readTime(*ref);
  if (const auto ref = map.get("output")) scene.output = readOutput(*ref);
  refuseKeysOfTheOtherModel(scene, map);
  resolveMaterialUses(scene, material_nodes);
  checkScene(scene, nodes);
  return scene;
}

std::string hexByte(unsigned char byte) {
  constexpr char kDigits[] = "0123456789abcdef";
  return std::string("0x") + kDigits[byte >> 4] + kDigits[byte & 0xF];
}

/// Binary files make yaml-cpp say odd things; say what is wrong instead.
void checkText(const std::string& text, const std::string& name) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    std::size_t follow = byte < 0x80           ? 0
                         : (byte >> 5) == 0x6  ? 1
                         : (byte >> 4) == 0xE  ? 2
                         : (byte >> 3) == 0x1E ? 3
                                               : 99;
    bool valid = byte != 0 && follow != 99 && i + follow < text.size();
    for (std::size_t k = 1; valid && k <= follow; ++k) {
      valid = (static_cast<unsigned char>(text[i + k]) >> 6) == 0x2;
    }
    if (!valid) {
      throw InputError(name + ":" + std::to_string(line) + ":" + std::to_string(column) +
                       ": not a YAML text file (byte " + hexByte(byte) +
                       " is not UTF-8 text); a scene is a UTF-8 YAML map of keys such as " +
                       joinNames(kTopKeys));
    }
    i += follow;
    if (byte == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
}

}  // namespace

SceneDef parseScene(const std::string& yaml_text, const std::string& name_for_errors,
                    const std::vector<std::string>& overrides) {
  checkText(yaml_text, name_for_errors);
  SceneSource source{name_for_errors, {}};
  YAML::Node root = loadSingleDocument(yaml_text, source);
  if (!root.IsDefined() || root.IsNull()) {
    throw InputError(name_for_errors + ":1:1: the scene is empty; expected a map of keys (" +
                     joinNames(kTopKeys) + ")");
  }
  const NodeRef root_ref(root, source);
  if (!root.IsMap()) {
    root_ref.failHere("the scene must be a map of keys (" + joinNames(kTopKeys) + "), got " +
                      root_ref.given());
  }
  applyOverrides(root, overrides, source);
  try {
    SceneDef scene = readSceneTree(NodeRef(root, source));
    scene.source_path = name_for_errors;
    // bed.file is relative to the scene file's folder; kept absolute, so that the run
    // folder's scene.yaml (and --resume) finds the same file.
    if (!scene.bed.file.empty()) {
      const std::filesystem::path folder = std::filesystem::path(name_for_errors).parent_path();
      scene.bed.file =
          std::filesystem::absolute(folder / scene.bed.file).lexically_normal().string();
    }
    return scene;
  } catch (const YAML::Exception& e) {
    // A conversion this reader did not guard; yaml-cpp names no key, the mark still helps.
    const std::string at = source.at(e.mark);
    throw InputError((at.empty() ? name_for_errors : at) + ": cannot read the scene: " + e.msg);
  }
}

SceneDef readScene(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(path + ": no such scene file" +
                     (std::filesystem::exists(path, error) ? " (it is not a regular file)" : ""));
  }
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  if (!file && !file.eof()) throw InputError(path + ": cannot read the scene file");
  return parseScene(text.str(), path, overrides);
}

}  // namespace crater
