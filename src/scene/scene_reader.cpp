// Scene text -> SceneDef: load (syntax errors, binary files), apply --set, read every section
// with its own checks, then the cross-field checks. Each section's keys are listed once here.
#include "scene/scene_reader.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "scene/did_you_mean.hpp"
#include "scene/material_reader.hpp"
#include "scene/number_text.hpp"
#include "scene/scene_checks.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/yaml_documents.hpp"
#include "scene/yaml_node_reader.hpp"

namespace crater {

namespace {

using Keys = std::vector<std::string_view>;

const Keys kTopKeys{"name", "thickness",  "gravity", "contact", "materials", "contacts", "domain",
                    "walls", "bed",  "projectile", "bodies",  "time",    "output"};
const Keys kContactKeys{"model",          "kn",       "kt_ratio",     "restitution",
                        "friction",       "friction_cap", "onset_correction",
                        "damping",        "gamma_n",  "gamma_t",
                        "youngs_modulus", "poisson"};
const Keys kDomainKeys{"width", "height"};
const Keys kWallsKeys{"left", "right", "bottom", "top", "friction", "restitution", "kn"};
const Keys kBedKeys{"size",        "density",       "count",           "seed",
                    "preparation", "settle_energy", "settle_max_time", "cache",
                    "file",        "format",        "overlap_tolerance", "relax",
                    "material"};
const Keys kSizeKeys{"kind", "diameter", "min", "max", "mean", "sigma", "diameters", "fractions"};
const Keys kProjectileKeys{"diameter",          "density",           "velocity", "omega",
                           "rotation",          "x",                 "y",        "gap",
                           "stop_speed",        "stop_hold",         "stop_depth_change",
                           "stop_depth_window", "end_at_stop",       "material"};
const Keys kBodyKeys{"x", "y", "radius", "density", "vx", "vy", "omega", "fixed", "rotation", "material"};
const Keys kTimeKeys{"end", "dt", "dt_fraction", "integrator", "max_overlap", "impact_speed"};
const Keys kOutputKeys{"interval", "states", "frames", "movie", "checkpoint", "sheet"};
const Keys kSheetKeys{"title"};
const Keys kCheckpointKeys{"interval", "wall_interval"};
const Keys kFramesKeys{"interval",     "width",        "height",       "colour", "colormap",
                       "colour_scale", "force_chains", "fringe_value", "camera"};
const Keys kMovieKeys{"fps",          "width",        "height",       "interval", "colour",
                      "colormap",     "colour_scale", "force_chains", "fringe_value", "camera"};
const Keys kCameraKeys{"mode", "window", "width", "splash"};

const Keys kColours{"force", "speed", "size", "photoelastic", "order"};
const Keys kColormaps{"viridis", "inferno", "magma", "cividis", "grey", "auto"};
const Keys kCameraModes{"auto", "domain", "window", "follow"};
const Keys kColourScales{"linear", "log"};
const Keys kPackingFormats{"csv", "lammps-data", "lammps-dump"};

constexpr std::int64_t kMaxGrains = 100000000;  // 1e8: beyond any run this code can do
constexpr std::int64_t kMaxImageSize = 8192;    // px, per side
constexpr double kFractionSumTolerance = 1.0e-6;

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

/// The relations between a distribution's parameters, for the kinds that use them.
void checkSize(const SizeDistributionDef& s, const MapReader& map) {
  const NodeRef& self = map.self();
  if (s.kind == SizeKind::kUniform || s.kind == SizeKind::kNormal) {
    if (!(s.min < s.max)) {
      const NodeRef at = map.get("max").value_or(map.get("min").value_or(self));
      at.failHere(self.key() + ".min must be < " + self.key() + ".max for kind " + std::string(nameOf(s.kind)) +
                  ", got min " + formatNumber(s.min) + " >= max " + formatNumber(s.max));
    }
  }
  if (s.kind == SizeKind::kNormal && (s.mean < s.min || s.mean > s.max)) {
    map.get("mean").value_or(self).failHere(self.key() + ".mean must be in [min, max] = [" +
                                            formatNumber(s.min) + ", " + formatNumber(s.max) +
                                            "], got " + formatNumber(s.mean));
  }
  if (s.kind != SizeKind::kDiscrete) return;
  const NodeRef diameters = map.get("diameters").value_or(self);
  if (s.diameters.empty()) {
    diameters.failHere(self.key() +
                       ".diameters: kind discrete needs a non-empty list of "
                       "diameters [m] and one number fraction per diameter");
  }
  const NodeRef fractions = map.get("fractions").value_or(self);
  if (s.fractions.size() != s.diameters.size()) {
    fractions.failHere(self.key() + ".fractions: must have one entry per diameter (" +
                       std::to_string(s.diameters.size()) + "), got " +
                       std::to_string(s.fractions.size()));
  }
  double sum = 0.0;
  for (const double f : s.fractions) sum += f;
  if (std::abs(sum - 1.0) > kFractionSumTolerance) {
    fractions.fail("must sum to 1 (within 1e-6), got a sum of " + formatNumber(sum));
  }
}

SizeDistributionDef readSize(const NodeRef& ref) {
  SizeDistributionDef s;
  const MapReader map(ref, kSizeKeys);
  enumChoice(map, "kind", s.kind);
  map.number("diameter", s.diameter, Bound::positive());
  map.number("min", s.min, Bound::positive());
  map.number("max", s.max, Bound::positive());
  map.number("mean", s.mean, Bound::positive());
  map.number("sigma", s.sigma, Bound::positive());
  if (const auto d = map.get("diameters")) s.diameters = readNumberList(*d, Bound::positive());
  if (const auto f = map.get("fractions")) s.fractions = readNumberList(*f, Bound::unitClosed());
  checkSize(s, map);
  return s;
}

BedDef readBed(const NodeRef& ref, MaterialUse& use) {
  BedDef b;
  const MapReader map(ref, kBedKeys);
  b.present = true;
  use = readMaterialUse(map, b.material);
  if (const auto size = map.get("size")) b.size = readSize(*size);
  map.number("density", b.density, Bound::positive());
  map.integer("count", b.count, 1, kMaxGrains);
  if (const auto seed = map.get("seed")) b.seed = readUnsigned(*seed);
  enumChoice(map, "preparation", b.preparation);
  map.number("settle_energy", b.settle_energy, Bound::positive());
  map.number("settle_max_time", b.settle_max_time, Bound::positive());
  map.flag("cache", b.cache);
  if (const auto file = map.get("file")) {
    b.file = readText(*file);
    if (b.file.empty()) file->fail("must be the path of a packing file, got ''");
  }
  // The given bed's own keys mean nothing to a deposited bed: refused there rather than
  // ignored (and dropped when the scene is written back).
  for (const char* key : {"format", "overlap_tolerance", "relax"}) {
    if (b.file.empty() && map.has(key)) {
      map.get(key)->fail(std::string("applies only to a given bed; add bed.file or remove bed.") + key);
    }
  }
  map.choice("format", b.format, kPackingFormats);
  map.number("overlap_tolerance", b.overlap_tolerance, Bound::unitOpenClosed());
  map.number("relax", b.relax, Bound::nonNegative());
  return b;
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

/// Encoders and PNG writers take even sizes; 8192 bounds the memory of one frame.
void readImageSize(const MapReader& map, std::string_view key, int& out) {
  const auto ref = map.get(key);
  if (!ref) return;
  const YAML::Node& node = ref->node();
  const auto value =
      node.IsScalar() && node.Tag() != "!" ? parseInteger(node.Scalar()) : std::nullopt;
  if (!value || *value <= 0 || *value > kMaxImageSize || *value % 2 != 0) {
    ref->fail("must be a positive even integer up to 8192 [px], got " +
              (node.IsScalar() ? node.Scalar() : ref->given()));
  }
  out = static_cast<int>(*value);
}

/// camera: {mode, window: [x0, y0, x1, y1], width, splash}; mode window needs a proper rectangle.
CameraDef readCamera(const NodeRef& ref) {
  CameraDef c;
  const MapReader map(ref, kCameraKeys);
  map.choice("mode", c.mode, kCameraModes);
  if (const auto window = map.get("window")) {
    const std::vector<double> w = readNumberList(*window, Bound::any());
    const std::string rule = "must be [x0, y0, x1, y1] [m] with x0 < x1 and y0 < y1, got ";
    if (w.size() != 4) window->fail(rule + window->given());
    if (!(w[0] < w[2]) || !(w[1] < w[3])) {
      window->fail(rule + "[" + formatNumber(w[0]) + ", " + formatNumber(w[1]) + ", " +
                   formatNumber(w[2]) + ", " + formatNumber(w[3]) + "]");
    }
    c.window = std::array<double, 4>{w[0], w[1], w[2], w[3]};
  }
  map.number("width", c.width, Bound::positive());
  map.number("splash", c.splash, Bound::nonNegative());
  if (c.mode == "window" && !c.window) {
    ref.fail("mode window needs window: [x0, y0, x1, y1] [m]");
  }
  return c;
}

/// The look both frames and movie have: colour map and scale, force chains, camera.
template <class Def>
void readLook(const MapReader& map, Def& def) {
  map.choice("colormap", def.colormap, kColormaps);
  map.choice("colour_scale", def.colour_scale, kColourScales);
  map.flag("force_chains", def.force_chains);
  map.optionalNumber("fringe_value", def.fringe_value, Bound::positive());
  if (const auto camera = map.get("camera")) def.camera = readCamera(*camera);
}

FramesDef readFrames(const NodeRef& ref) {
  FramesDef f;
  const MapReader map(ref, kFramesKeys);
  f.present = true;
  map.number("interval", f.interval, Bound::positive());
  readImageSize(map, "width", f.width);
  readImageSize(map, "height", f.height);
  map.choice("colour", f.colour, kColours);
  readLook(map, f);
  return f;
}

MovieDef readMovie(const NodeRef& ref) {
  MovieDef m;
  const MapReader map(ref, kMovieKeys);
  m.present = true;
  map.number("fps", m.fps, Bound::positive());
  readImageSize(map, "width", m.width);
  readImageSize(map, "height", m.height);
  map.optionalNumber("interval", m.interval, Bound::positive());
  map.choice("colour", m.colour, kColours);
  readLook(map, m);
  return m;
}

OutputDef readOutput(const NodeRef& ref) {
  OutputDef o;
  const MapReader map(ref, kOutputKeys);
  map.number("interval", o.interval, Bound::positive());
  map.flag("states", o.states);
  if (const auto checkpoint = map.get("checkpoint")) {
    const MapReader c(*checkpoint, kCheckpointKeys);
    c.number("interval", o.checkpoint.interval, Bound::nonNegative());
    c.number("wall_interval", o.checkpoint.wall_interval, Bound::nonNegative());
  }
  if (const auto frames = map.get("frames")) o.frames = readFrames(*frames);
  if (const auto movie = map.get("movie")) o.movie = readMovie(*movie);
  if (const auto sheet = map.get("sheet")) {
    const MapReader s(*sheet, kSheetKeys);
    if (const auto title = s.get("title")) o.sheet.title = readText(*title);
  }
  return o;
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
