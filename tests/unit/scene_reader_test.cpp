// The scene reader: every malformed input gives a message with file:line:col, the key, what is
// allowed and what was given; defaults, --set and the writer's round trip do what they say.
#include "scene/scene_reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "scene/did_you_mean.hpp"
#include "scene/number_text.hpp"

namespace crater {
namespace {

const char* const kFile = "scenes/a.yaml";

std::string errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parseScene(text, kFile, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

struct BadCase {
  const char* label;
  std::string text;
  std::vector<std::string> overrides;
  std::vector<std::string> expected;  ///< substrings of the message
};
// clang-format on

// ctest lists each row by its label, not by its bytes.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.label; }

const std::string kBox = "domain: {width: 0.1, height: 0.2}\n";

// Columns are 1-based: in "  restitution: 1.5" the value starts at column 16.
// clang-format off
const std::vector<BadCase> kBadCases = {
    {"out of range", "name: a\ncontact:\n  restitution: 1.5\n", {},
     {"scenes/a.yaml:3:16: contact.restitution: must be in (0, 1], got 1.5"}},
    {"unknown top key", "name: a\ncontct:\n  kn: 1\n", {},
     {"scenes/a.yaml:2:1: unknown key 'contct' (did you mean 'contact'?); allowed: name, "
     "thickness, gravity, contact"}},
    {"unknown nested key", "contact:\n  restitusion: 0.5\n", {},
     {"scenes/a.yaml:2:3:", "unknown key 'contact.restitusion'",
     "did you mean 'contact.restitution'?", "allowed in contact: model, kn, kt_ratio"}},
    {"unknown key, no near match", "zebra: 1\n", {}, {"1:1:", "unknown key 'zebra'; allowed:"}},
    {"negative depth rest band", "projectile: {stop_depth_change: -0.01}\n", {},
     {"scenes/a.yaml:1:33: projectile.stop_depth_change: must be >= 0, got -0.01"}},
    {"given-bed key on a deposited bed", "bed:\n  relax: 0.01\n", {},
     {"scenes/a.yaml:2:10: bed.relax: applies only to a given bed; add bed.file or remove bed.relax"}},
    {"typo in the depth rest window", "projectile: {stop_depth_windw: 0.005}\n", {},
     {"unknown key 'projectile.stop_depth_windw'", "did you mean 'projectile.stop_depth_window'?"}},
    {"syntax error", "contact: [1, 2\nbed: 3\n", {}, {"scenes/a.yaml:2:", "YAML syntax error"}},
    {"empty file", "", {}, {"scenes/a.yaml:1:1:", "the scene is empty", "name, thickness"}},
    {"only comments", "# nothing here\n", {}, {"scenes/a.yaml:1:1:", "empty"}},
    {"binary garbage", std::string("name: \x00\x01\xff\xfe", 10), {},
     {"scenes/a.yaml:1:7:", "not a YAML text file (byte 0x00"}},
    {"two documents", "name: a\n---\nname: b\n", {},
     {"scenes/a.yaml:3:1:", "one YAML document, got 2"}},
    {"invalid UTF-8", "name: caf\xe9\n", {}, {"scenes/a.yaml:1:10:", "byte 0xe9 is not UTF-8"}},
    {"top level list", "- 1\n- 2\n", {}, {"scenes/a.yaml:1:1:", "must be a map", "got a list"}},
    {"top level scalar", "hello\n", {}, {"1:1:", "must be a map", "got 'hello'"}},
    {"string for number", "thickness: abc\n", {},
     {"scenes/a.yaml:1:12: thickness: must be a number > 0, got 'abc'"}},
    {"quoted number", "thickness: \"1.5e-3\"\n", {}, {"1:12:", "thickness", "quoted string"}},
    {"map for number", "contact:\n  kn: {a: 1}\n", {},
     {"2:7:", "contact.kn: must be a number > 0, got a map"}},
    {"map for list", "bodies: {x: 1}\n", {}, {"1:9:", "bodies: must be a list", "got a map"}},
    {"nan", "contact:\n  kn: .nan\n", {}, {"2:7:", "contact.kn: must be a finite number", ".nan"}},
    {"inf", "time:\n  end: .inf\n", {},
     {"2:8:", "time.end: must be a finite number > 0, got .inf"}},
    {"null for number", "time:\n  end:\n", {}, {"2:3:", "time.end", "got nothing"}},
    {"negative radius", "bodies:\n  - {x: 0, y: 0, radius: -1e-3}\n", {},
     {"2:26: bodies[0].radius: must be > 0, got -1e-3"}},
    {"zero thickness", "thickness: 0\n", {}, {"thickness: must be > 0, got 0"}},
    {"zero bed density", kBox + "bed:\n  density: 0\n", {}, {"3:12:", "bed.density: must be > 0"}},
    {"negative kn", "contact: {kn: -5}\n", {}, {"1:15:", "contact.kn: must be > 0, got -5"}},
    {"zero domain width", "domain: {width: 0, height: 1}\n", {}, {"1:17:", "domain.width", "> 0"}},
    {"zero output interval", "output: {interval: 0}\n", {}, {"output.interval: must be > 0"}},
    {"negative frames interval", "output:\n  frames: {interval: -1}\n", {},
     {"2:22:", "output.frames.interval: must be > 0, got -1"}},
    {"zero dt", "time: {dt: 0}\n", {}, {"1:12:", "time.dt: must be > 0, got 0"}},
    {"word for dt", "time: {dt: fast}\n", {}, {"time.dt: must be auto or a number > 0", "'fast'"}},
    {"zero time end", "time: {end: 0}\n", {}, {"time.end: must be > 0"}},
    {"dt_fraction above 1", "time: {dt_fraction: 1.5}\n", {},
     {"time.dt_fraction: must be in (0, 1], got 1.5"}},
    {"restitution zero", "contact: {restitution: 0}\n", {}, {"must be in (0, 1], got 0"}},
    {"negative friction", "contact: {friction: -0.1}\n", {}, {"contact.friction: must be >= 0"}},
    {"zero kt_ratio", "contact: {kt_ratio: 0}\n", {}, {"contact.kt_ratio: must be > 0, got 0"}},
    {"zero count", kBox + "bed: {count: 0}\n", {},
     {"2:14:", "bed.count: must be an integer in [1, 100000000], got 0"}},
    {"absurd count", kBox + "bed: {count: 2e8}\n", {}, {"bed.count", "[1, 100000000]", "2e8"}},
    {"fractional count", kBox + "bed: {count: 10.5}\n", {}, {"bed.count", "integer", "10.5"}},
    {"negative seed", kBox + "bed: {seed: -1}\n", {}, {"bed.seed: must be an integer >= 0"}},
    {"size kind", kBox + "bed:\n  size: {kind: unifrom}\n", {},
     {"3:16:", "bed.size.kind: must be one of mono | uniform | discrete | normal",
     "got 'unifrom' (did you mean 'uniform'?)"}},
    {"rotation", "projectile: {rotation: spinning}\n", {},
     {"projectile.rotation: must be one of free | locked | driven, got 'spinning'"}},
    {"integrator", "time: {integrator: verlet}\n", {},
     {"time.integrator: must be one of velocity_verlet | symplectic_euler, got 'verlet'"}},
    {"friction cap", "contact: {friction_cap: elastik}\n", {},
     {"elastic | total", "did you mean 'elastic'?"}},
    {"damping", "contact: {damping: lamps}\n", {},
     {"1:20:", "contact.damping: must be one of restitution | lammps", "did you mean 'lammps'?"}},
    {"gamma_n without lammps", "contact: {gamma_n: 3.0e5}\n", {},
     {"1:20:", "contact.gamma_n: applies only with contact.damping: lammps"}},
    {"gamma_t without lammps", "contact: {damping: restitution, gamma_t: 1.0e5}\n", {},
     {"contact.gamma_t: applies only with contact.damping: lammps"}},
    {"elastic cap with lammps", "contact: {damping: lammps, friction_cap: elastic}\n", {},
     {"contact.friction_cap: must be total with contact.damping: lammps"}},
    {"negative gamma_n", "contact: {damping: lammps, gamma_n: -1}\n", {},
     {"contact.gamma_n: must be >= 0, got -1"}},
    {"gamma_t with gamma_n 0", "contact: {damping: lammps, gamma_n: 0, gamma_t: 1.0e5}\n", {},
     {"contact.gamma_t: needs contact.gamma_n > 0"}},
    {"lammps given bed with walls.restitution", kBox + "contact: {damping: lammps, gamma_n: 3.0e5}\n"
     "walls: {restitution: 0.5}\nbed: {file: bed.csv}\n", {},
     {"walls.restitution with contact.damping: lammps sets the walls' gamma_n", "remove it"}},
    {"lammps given bed without gamma_n", kBox + "contact: {damping: lammps}\nbed: {file: bed.csv}\n", {},
     {"3:6: contact.damping: lammps takes gamma_n from contact.restitution", "give contact.gamma_n"}},
    {"lammps damping under hertz", "contact: {model: hertz, damping: lammps}\n", {},
     {"1:34: contact.damping: lammps is gran/hooke/history's linear spring and cannot go with "
      "contact.model: hertz"}},
    {"contact model", "contact: {model: herts}\n", {},
     {"1:18: contact.model: must be one of linear | hertz, got 'herts' (did you mean 'hertz'?)"}},
    {"zero Young's modulus", "contact: {model: hertz, youngs_modulus: 0}\n", {},
     {"1:41: contact.youngs_modulus: must be > 0, got 0"}},
    {"Poisson's ratio above 1/2", "contact: {model: hertz, poisson: 0.6}\n", {},
     {"contact.poisson: must be in (-1, 0.5], got 0.6"}},
    {"Poisson's ratio of -1", "contact: {model: hertz, poisson: -1}\n", {},
     {"contact.poisson: must be in (-1, 0.5], got -1"}},
    {"Hertz key under linear", "contact: {youngs_modulus: 1e9}\n", {},
     {"1:27: contact.youngs_modulus: applies only to contact.model: hertz; add contact.model: hertz "
      "or remove contact.youngs_modulus"}},
    {"linear key under hertz", "contact: {kt_ratio: 0.3}\n", {"contact.model=hertz"},
     {"contact.kt_ratio: applies only to contact.model: linear", "contact.youngs_modulus and contact.poisson"}},
    {"wall stiffness under hertz", kBox + "contact: {model: hertz}\nwalls: {kn: 1e7}\n", {},
     {"3:13: walls.kn: applies only to contact.model: linear"}},
    {"impact speed under linear", "time: {impact_speed: 30}\n", {},
     {"1:22: time.impact_speed: applies only to contact.model: hertz"}},
    {"zero impact speed", "contact: {model: hertz}\ntime: {impact_speed: 0}\n", {},
     {"2:22: time.impact_speed: must be > 0, got 0"}},
    {"colour", "output:\n  frames: {colour: red}\n", {},
     {"output.frames.colour: must be one of force | speed | size | photoelastic | order, got 'red'"}},
    {"preparation", kBox + "bed: {preparation: poured}\n", {},
     {"bed.preparation: must be one of ballistic, got 'poured'"}},
    {"fractions sum", kBox + "bed:\n  size: {kind: discrete, diameters: [1e-3, 2e-3], "
     "fractions: [0.5, 0.4]}\n", {},
     {"3:62:", "bed.size.fractions: must sum to 1 (within 1e-6), got a sum of 0.9"}},
    {"fractions length", kBox + "bed:\n  size: {kind: discrete, diameters: [1e-3, 2e-3], "
     "fractions: [1]}\n", {}, {"bed.size.fractions", "one entry per diameter (2), got 1"}},
    {"discrete without diameters", kBox + "bed:\n  size: {kind: discrete}\n", {},
     {"bed.size.diameters", "non-empty list"}},
    {"min above max", kBox + "bed:\n  size: {kind: uniform, min: 3e-3, max: 2e-3}\n", {},
     {"3:41:", "bed.size.min must be < bed.size.max", "min 0.003 >= max 0.002"}},
    {"list of words for diameters", kBox + "bed:\n  size: {diameters: 1e-3}\n", {},
     {"bed.size.diameters: must be a list of numbers > 0, got '1e-3'"}},
    {"odd frame width", "output:\n  frames: {width: 1921}\n", {},
     {"2:19:", "output.frames.width: must be a positive even integer up to 8192", "got 1921"}},
    {"huge movie height", "output:\n  movie: {height: 10000}\n", {},
     {"output.movie.height", "even integer up to 8192", "got 10000"}},
    {"zero fps", "output:\n  movie: {fps: 0}\n", {}, {"output.movie.fps: must be > 0"}},
    {"colour map", "output:\n  frames: {colormap: jet}\n", {},
     {"output.frames.colormap: must be one of viridis | inferno | magma | cividis | grey | auto, got 'jet'"}},
    {"camera mode", "output:\n  movie: {camera: {mode: folow}}\n", {},
     {"output.movie.camera.mode", "domain | window | follow", "did you mean 'follow'?"}},
    {"camera window missing", "output:\n  frames: {camera: {mode: window}}\n", {},
     {"2:20:", "output.frames.camera: mode window needs window: [x0, y0, x1, y1]"}},
    {"camera window upside down", "output:\n  frames: {camera: {window: [0, 1, 1, 0]}}\n", {},
     {"output.frames.camera.window: must be [x0, y0, x1, y1] [m] with x0 < x1 and y0 < y1",
      "got [0, 1, 1, 0]"}},
    {"camera window of three", "output:\n  frames: {camera: {window: [0, 0, 1]}}\n", {},
     {"output.frames.camera.window", "got a list of 3 entries"}},
    {"camera width", "name: a\n", {"output.frames.camera.width=0"},
     {"--set output.frames.camera.width", "must be > 0"}},
    {"force chains flag", "output:\n  frames: {force_chains: lots}\n", {},
     {"output.frames.force_chains"}},
    {"max overlap", "time: {max_overlap: 0}\n", {}, {"time.max_overlap: must be in (0, 1]"}},
    {"bad flag", kBox + "walls: {left: maybe}\n", {},
     {"2:15:", "walls.left: must be true or false, got 'maybe'"}},
    {"velocity of three", "projectile: {velocity: [0, -35, 1]}\n", {},
     {"projectile.velocity: must be a list of two numbers [x, y], got a list of 3 entries"}},
    {"word in gravity", "gravity: [0, down]\n", {},
     {"1:14:", "gravity[1]: must be a number, got 'down'"}},
    {"name with slash", "name: runs/x\n", {}, {"1:7:", "name: must be a folder name", "'runs/x'"}},
    {"duplicate key", "thickness: 1e-3\nthickness: 2e-3\n", {},
     {"2:1:", "duplicate key 'thickness'", "first given at scenes/a.yaml:1:12"}},
    {"body without y", "bodies:\n  - {x: 0, radius: 1e-3}\n", {},
     {"2:5:", "bodies[0]: missing key 'y'"}},
    {"projectile list entry", "projectile:\n  - {diameter: 0.01}\n  - {diamter: 0.01}\n", {},
     {"3:6:", "unknown key 'projectile[1].diamter'", "did you mean 'projectile[1].diameter'?"}},
    {"bodies overlap",
     "bodies:\n  - {x: 0, y: 0, radius: 1e-3}\n  - {x: 5e-3, y: 0, radius: 1e-3}\n"
     "  - {x: 1.5e-3, y: 0, radius: 1e-3}\n", {},
     {"4:5: bodies[2]: overlaps bodies[0] by 0.0005 m", "centres 0.0015 m apart"}},
    {"body outside box", kBox + "bodies:\n  - {x: 0.0995, y: 0.1, radius: 1e-3}\n", {},
     {"3:9: bodies[0].x: must be in [r, domain.width - r] = [0.001, 0.099] m", "got 0.0995"}},
    {"body below floor", kBox + "bodies:\n  - {x: 0.05, y: 0, radius: 1e-3}\n", {},
     {"3:18: bodies[0].y", "domain.height - r"}},
    {"walls without domain", "walls: {top: true}\n", {},
     {"scenes/a.yaml:1:8: walls: need a domain", "add domain: {width: .., height: ..}"}},
    {"bed without domain", "bed: {count: 10}\n", {}, {"1:6: bed: needs a domain"}},
    {"projectile x outside", kBox + "projectile: {diameter: 0.012, x: 0.095}\n", {},
     {"2:34: projectile.x: must be in [r, domain.width - r] = [0.006, 0.094] m", "got 0.095"}},
    {"projectile too wide", kBox + "projectile: {diameter: 0.15}\n", {},
     {"projectile.diameter: must fit in the domain"}},
    {"projectile overlaps body",
     "bodies:\n  - {x: 0, y: 0, radius: 1e-3}\nprojectile: {x: 0, y: 0.002, diameter: 4e-3}\n", {},
     {"3:13: projectile: overlaps bodies[0]"}},
    {"--set out of range", "name: a\n", {"contact.restitution=2"},
     {"--set contact.restitution: contact.restitution: must be in (0, 1], got 2"}},
    {"--set unknown key", "contact: {kn: 1e6}\n", {"contact.restitushion=0.3"},
     {"--set contact.restitushion: unknown key 'contact.restitushion'",
     "did you mean 'contact.restitution'?"}},
    {"--set unknown section", "name: a\n", {"projectle.x=0.1"},
     {"--set projectle.x: unknown key 'projectle' (did you mean 'projectile'?)"}},
    {"--set missing list entry", "bodies:\n  - {x: 0, y: 0}\n", {"bodies.3.vx=1"},
     {"--set bodies.3.vx: bodies has 1 entry (indices 0 to 0)"}},
    {"--set without =", "name: a\n", {"time.end"}, {"--set time.end: expected KEY=VALUE"}},
    {"--set bad YAML", "name: a\n", {"gravity=[0,"}, {"--set gravity: cannot read VALUE"}},
    {"--set into a scalar", "time: {end: 1}\n", {"time.end.x=1"},
     {"--set time.end.x: time.end is a single value ('1')"}},
    {"--set key on a list", "projectile: [{x: 0.01}, {x: 0.02}]\n", {"projectile.x=0.1"},
     {"--set projectile.x: projectile is a list of 2 entries", "projectile[0].x"}},
    {"--set index into a map", "time: {end: 1}\n", {"time[1].end=2"},
     {"--set time[1].end: time is not a list, so [1] names nothing"}},
    {"--set bad vector entry", "name: a\n", {"projectile.velocity=[0, fast]"},
     {"--set projectile.velocity: projectile.velocity[1]: must be a number, got 'fast'"}},
    {"--set wall flag as a number", kBox + "walls: {top: false}\n", {"walls.top=1"},
     {"--set walls.top: walls.top: must be true or false, got '1'"}},
    {"--set fractional count", kBox + "bed: {count: 100}\n", {"bed.count=1.5e0"},
     {"--set bed.count: bed.count: must be an integer in [1, 100000000], got 1.5e0"}},
    {"--set fractional seed", kBox + "bed: {seed: 2}\n", {"bed.seed=2.5"},
     {"--set bed.seed: bed.seed: must be an integer >= 0", "got 2.5"}},
    {"--set fractional image size", "output:\n  frames: {width: 640}\n", {"output.frames.width=1.281e3"},
     {"--set output.frames.width: output.frames.width: must be a positive even integer up to 8192 [px], "
      "got 1.281e3"}},
    // The issue's list, case by case, where the rows above leave a gap.
    {"wall restitution above 1", kBox + "walls: {restitution: 1.2}\n", {},
     {"2:22:", "walls.restitution: must be in (0, 1], got 1.2"}},
    {"wall friction below 0", kBox + "walls: {friction: -0.5}\n", {},
     {"2:19:", "walls.friction: must be >= 0, got -0.5"}},
    {"minus inf", "gravity: [0, -.inf]\n", {},
     {"1:14:", "gravity[1]: must be a finite number, got -.inf"}},
    {"number beyond a double", "contact: {kn: 1e400}\n", {},
     {"1:15:", "contact.kn: must be a number > 0 that a double holds", "got 1e400"}},
    {"true for a number", "thickness: true\n", {},
     {"1:12:", "thickness: must be a number > 0, got 'true'"}},
    {"list for a name", "name: [a, b]\n", {},
     {"1:7:", "name: must be a string, got a list of 2 entries"}},
    {"number for a section", "time: 5\n", {},
     {"1:7:", "time: must be a map of keys (end, dt", "got '5'"}},
    {"zero projectile diameter", "projectile: {diameter: 0}\n", {},
     {"1:24:", "projectile.diameter: must be > 0, got 0"}},
    {"negative grain diameter", kBox + "bed:\n  size: {kind: mono, diameter: -1e-3}\n", {},
     {"3:32:", "bed.size.diameter: must be > 0, got -1e-3"}},
    {"negative domain height", "domain: {width: 1, height: -2}\n", {},
     {"1:28:", "domain.height: must be > 0, got -2"}},
    {"1e12 grains", kBox + "bed: {count: 1e12}\n", {},
     {"2:14:", "bed.count: must be an integer in [1, 100000000], got 1e12"}},
    {"count beyond int64", kBox + "bed: {count: 1e30}\n", {}, {"bed.count", "got 1e30"}},
    {"bed larger than the box",
     "domain: {width: 0.08, height: 0.02}\nbed: {size: {kind: mono, diameter: 1.5e-3}, "
     "count: 2000}\n", {},
     {"2:6: bed: 2000 grains cover 0.003534 m^2", "(0.08 x 0.02 m)",
      "densest packing (0.907 of 0.0016 m^2); lower bed.count or enlarge the domain"}},
    {"projectile y outside", kBox + "projectile: {diameter: 0.01, x: 0.05, y: 0.3}\n", {},
     {"2:42: projectile.y: must be in [r, domain.height - r] = [0.005, 0.195] m", "got 0.3"}},
    {"dropped projectile above the box", kBox + "projectile: {diameter: 0.01, gap: 0.5}\n", {},
     {"2:13: projectile: without y it is placed gap = 0.5 m", "top is at least at 0.51 m",
      "above domain.height = 0.2 m; lower projectile.gap or give projectile.y"}},
    {"png file", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), {},
     {"scenes/a.yaml:1:1:", "not a YAML text file (byte 0x89"}},
    {"typo in a choice value", "time: {integrator: velocity_verlat}\n", {},
     {"1:20:", "did you mean 'velocity_verlet'?"}},
    {"typo in a deep key", "output:\n  movie: {camera: {widht: 0.1}}\n", {},
     {"2:20:", "unknown key 'output.movie.camera.widht'",
      "did you mean 'output.movie.camera.width'?", "allowed in output.movie.camera: mode, window"}},
    {"tab indentation", "time:\n\tend: 1\n", {}, {"scenes/a.yaml:2:", "YAML syntax error"}},
    {"deep nesting", "gravity: " + std::string(3000, '[') + std::string(3000, ']') + "\n", {},
     {"scenes/a.yaml:1:", "YAML syntax error: nested more than"}},
    {"materials: not a list", "materials: glass\n", {}, {"1:12:", "materials: must be a list of material maps"}},
    {"materials: a material without a name", "materials: [{density: 2500}]\n", {},
     {"materials[0]: missing key 'name'"}},
    {"materials: the reserved name contact", "materials: [{name: contact}]\n", {},
     {"materials[0].name: 'contact' is the name of contact's own values"}},
    {"materials: a name twice", "materials: [{name: glass}, {name: glass}]\n", {},
     {"1:35:", "materials[1].name: material 'glass' is defined twice"}},
    {"materials: youngs_modulus under the linear law", "materials: [{name: glass, youngs_modulus: 6.3e10}]\n", {},
     {"materials[0].youngs_modulus: applies only to contact.model: hertz"}},
    {"materials: restitution under lammps damping",
     "contact: {damping: lammps, gamma_n: 10}\nmaterials: [{name: glass, restitution: 0.5}]\n", {},
     {"materials[0].restitution: does not apply under contact.damping: lammps", "allowed per material and pair: friction"}},
    {"materials: restitution out of range", "materials: [{name: glass, restitution: 1.5}]\n", {},
     {"materials[0].restitution: must be in (0, 1], got 1.5"}},
    {"materials: negative friction", "materials: [{name: glass, friction: -0.1}]\n", {},
     {"materials[0].friction: must be >= 0"}},
    {"materials: negative density", "materials: [{name: glass, density: -1}]\n", {},
     {"materials[0].density: must be > 0"}},
    {"materials: unknown key", "materials: [{name: glass, frction: 0.1}]\n", {},
     {"unknown key 'materials[0].frction'", "did you mean 'materials[0].friction'?"}},
    {"materials: a body names an unknown one", "materials: [{name: glass}, {name: steel}]\nbodies: [{x: 0, y: 0, material: steal}]\n",
     {}, {"2:33:", "bodies[0].material: unknown material 'steal' (did you mean 'steel'?); known: glass, steel"}},
    {"materials: the bed names one without a table", "domain: {}\nbed: {material: glass}\n", {},
     {"bed.material: names material 'glass', but the scene has no materials: list"}},
    {"materials: a density that disagrees", "materials: [{name: steel, density: 7800}]\nprojectile: {density: 7000, material: steel}\n",
     {}, {"projectile.density: is 7000 but material 'steel' has density 7800"}},
    {"contacts: a pair names an unknown material",
     "materials: [{name: glass}, {name: steel}]\ncontacts: [{pair: [glass, iron], friction: 0.1}]\n", {},
     {"2:27:", "contacts[0].pair[1]: unknown material 'iron'; known: glass, steel"}},
    {"contacts: a pair twice",
     "materials: [{name: glass}, {name: steel}]\ncontacts: [{pair: [glass, steel], friction: 0.1}, {pair: [steel, glass], friction: 0.2}]\n",
     {}, {"contacts[1].pair: the pair [steel, glass] has an entry already"}},
    {"contacts: a pair of three", "materials: [{name: glass}]\ncontacts: [{pair: [glass, glass, glass], friction: 0.1}]\n", {},
     {"contacts[0].pair: must name two materials [a, b]"}},
    {"contacts: an entry that sets nothing", "materials: [{name: glass}]\ncontacts: [{pair: [glass, glass]}]\n", {},
     {"contacts[0]: gives neither restitution nor friction"}},
    {"contacts: restitution out of range", "materials: [{name: glass}]\ncontacts: [{pair: [glass, glass], restitution: 0}]\n", {},
     {"contacts[0].restitution: must be in (0, 1], got 0"}},
    // Found by tests/fuzz (scripts/fuzz.sh); the inputs are in tests/fuzz/regressions/.
    {"fuzz: stray comma (yaml-cpp LoadAll looped forever)", ",Up\n", {},
     {"scenes/a.yaml:1:1: YAML syntax error: unexpected ','"}},
    {"fuzz: comma after a document", "name: a\n---\n, b\n", {},
     {"YAML syntax error: unexpected ','"}},
    {"fuzz: --set inside a list entry that is a value (yaml-cpp threw)", "projectile:\n  - 0.01\n",
     {"projectile[0].x=0.3"},
     {"--set projectile[0].x: projectile[0] is a single value ('0.01'), so it has no key 'x'"}},
};

class BadSceneTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadSceneTest, MessageSaysWhereWhatAndWhy) {
  const BadCase& c = GetParam();
  const std::string message = errorOf(c.text, c.overrides);
  for (const std::string& part : c.expected) {
    EXPECT_NE(message.find(part), std::string::npos)
        << "case '" << c.label << "': message\n  " << message << "\nlacks\n  " << part;
  }
}

INSTANTIATE_TEST_SUITE_P(Table, BadSceneTest, ::testing::ValuesIn(kBadCases),
                         [](const ::testing::TestParamInfo<BadCase>& row) {
                           return "case" + std::to_string(row.index);
                         });

// Splits "a, b, c" into its items.
std::vector<std::string> commaList(const std::string& text) {
  std::vector<std::string> items;
  std::size_t from = 0;
  while (from < text.size()) {
    const std::size_t comma = std::min(text.find(", ", from), text.size());
    items.push_back(text.substr(from, comma - from));
    from = comma + 2;
  }
  return items;
}

// The top-level keys the reader allows, as its own unknown-key message lists them.
std::vector<std::string> allowedTopLevelKeys() {
  const std::string message = errorOf("zebra: 1\n");
  const std::size_t at = message.find("allowed: ");
  if (at == std::string::npos) return {};
  return commaList(message.substr(at + 9));
}

// The keys of the "Top level" table of docs/scene-keys.md (rows "| `key` | ...").
std::vector<std::string> documentedTopLevelKeys() {
  std::ifstream in(std::string(CRATER_SOURCE_DIR) + "/docs/scene-keys.md");
  std::vector<std::string> keys;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) inside = line == "## Top level";
    if (inside && line.rfind("| `", 0) == 0) keys.push_back(line.substr(3, line.find('`', 3) - 3));
  }
  return keys;
}

// Whether `message` names `key` as the value at fault: "KEY:", "KEY." or "KEY[" right after
// the location (": ") or a quote, as in "a.yaml:1:7: name: ..." or "unknown key 'time.endd'".
bool namesKey(const std::string& message, const std::string& key) {
  for (const char* before : {": ", "'"}) {
    for (const char after : {':', '.', '['}) {
      if (message.find(std::string(before) + key + after) != std::string::npos) return true;
    }
  }
  return false;
}

// Every top-level key the reader allows is in the docs' table, and has a row in kBadCases
// whose message (the reader's, not the row's expectation) names that key as the fault: a
// key added without a bad-input row fails here. Rows are told apart by label.
TEST(SceneReader, EveryTopLevelKeyHasABadCase) {
  const std::vector<std::string> allowed = allowedTopLevelKeys();
  ASSERT_GE(allowed.size(), 5u) << errorOf("zebra: 1\n");
  EXPECT_EQ(documentedTopLevelKeys(), allowed) << "docs/scene-keys.md's top-level table";
  std::vector<std::string> messages;
  for (const BadCase& c : kBadCases) messages.push_back(errorOf(c.text, c.overrides));
  for (const std::string& key : allowed) {
    const bool covered = std::any_of(messages.begin(), messages.end(),
                                     [&](const std::string& m) { return namesKey(m, key); });
    EXPECT_TRUE(covered) << "no bad case names the key '" << key << "'";
  }
  std::set<std::string> labels;
  for (const BadCase& c : kBadCases) EXPECT_TRUE(labels.insert(c.label).second) << "label twice: " << c.label;
}

TEST(SceneReader, MinimalSceneTakesEveryDefault) {
  const SceneDef scene = parseScene("name: tiny\n", "tiny.yaml");
  SceneDef expected;
  expected.name = "tiny";
  expected.source_path = "tiny.yaml";
  EXPECT_EQ(scene, expected);
  EXPECT_DOUBLE_EQ(scene.contact.kn, 2.5e6);
  EXPECT_DOUBLE_EQ(scene.contact.kt_ratio, 2.0 / 7.0);
  EXPECT_FALSE(scene.domain.present);
  EXPECT_FALSE(scene.bed.present);
  EXPECT_TRUE(scene.projectiles.empty());
  EXPECT_FALSE(scene.time.dt.has_value());
  EXPECT_FALSE(scene.output.frames.present);
  EXPECT_FALSE(scene.output.movie.present);
}

TEST(SceneReader, PresenceFlagsFollowTheKeys) {
  const SceneDef scene = parseScene(
      "domain: {width: 0.3, height: 0.4}\nbed:\nprojectile:\noutput:\n  frames: {interval: 1e-3}\n",
      kFile);
  EXPECT_TRUE(scene.domain.present);
  EXPECT_DOUBLE_EQ(scene.domain.width, 0.3);
  EXPECT_TRUE(scene.bed.present);  // an empty bed: section means a bed of defaults
  EXPECT_EQ(scene.bed.count, 16000);
  ASSERT_EQ(scene.projectiles.size(), 1u);
  EXPECT_FALSE(scene.projectiles[0].x.has_value());
  EXPECT_TRUE(scene.output.frames.present);
  EXPECT_DOUBLE_EQ(scene.output.frames.interval, 1e-3);
  EXPECT_EQ(scene.output.frames.width, 1920);
  EXPECT_FALSE(scene.output.movie.present);
}

const std::string kFullScene = R"(name: two-disks
thickness: 1.5e-3
gravity: [0, -9.81]
contact: {kn: 2.5e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.24, height: 0.5}
walls: {left: true, right: true, bottom: true, top: false, friction: 0.4, restitution: 0.6}
bed:
  size: {kind: discrete, diameters: [1.0e-3, 2.0e-3], fractions: [0.25, 0.75]}
  count: 1e4
  seed: 18446744073709551615
projectile: {diameter: 12e-3, velocity: [1, -35], x: 0.12, rotation: locked}
bodies:
  - {x: 0.01, y: 0.01, radius: 1.0e-3, density: 2500, vx: 1.0, vy: 0.0, omega: 0.0}
  - {x: 0.0125, y: 0.01, radius: 1.0e-3, density: 2500, vx: -1.0, fixed: false}
time: {end: 0.02, dt: auto, dt_fraction: 0.02, integrator: symplectic_euler}
output:
  interval: 1.0e-4
  frames: {interval: 2.0e-3, width: 1920, height: 1080, colour: force}
  movie: {fps: 30, width: 1280, height: 720}
)";

TEST(SceneReader, ReadsTheInterfaceExample) {
  const SceneDef s = parseScene(kFullScene, kFile);
  EXPECT_EQ(s.name, "two-disks");
  EXPECT_DOUBLE_EQ(s.gravity[1], -9.81);
  EXPECT_DOUBLE_EQ(*s.walls.friction, 0.4);
  EXPECT_FALSE(s.walls.kn.has_value());
  EXPECT_EQ(s.bed.size.kind, SizeKind::kDiscrete);
  EXPECT_EQ(s.bed.size.fractions, (std::vector<double>{0.25, 0.75}));
  EXPECT_EQ(s.bed.count, 10000);
  EXPECT_EQ(s.bed.seed, 18446744073709551615ull);
  ASSERT_EQ(s.projectiles.size(), 1u);
  EXPECT_EQ(s.projectiles[0].rotation, RotationKind::kLocked);
  EXPECT_DOUBLE_EQ(*s.projectiles[0].x, 0.12);
  ASSERT_EQ(s.bodies.size(), 2u);
  EXPECT_DOUBLE_EQ(s.bodies[1].vx, -1.0);
  EXPECT_FALSE(s.time.dt.has_value());
  EXPECT_EQ(s.time.integrator, IntegratorKind::kSymplecticEuler);
  EXPECT_EQ(s.output.movie.width, 1280);
  EXPECT_FALSE(s.output.movie.interval.has_value());
}

TEST(SceneReader, ProjectileListAndExplicitDt) {
  const SceneDef s = parseScene(
      "projectile:\n  - {diameter: 1e-2, x: 0.1, y: 0.5}\n  - {diameter: 2e-2, x: 0.3, y: 0.5}\n"
      "time: {dt: 1e-6}\n",
      kFile);
  ASSERT_EQ(s.projectiles.size(), 2u);
  EXPECT_DOUBLE_EQ(s.projectiles[1].diameter, 2e-2);
  EXPECT_DOUBLE_EQ(*s.projectiles[1].x, 0.3);
  ASSERT_TRUE(s.time.dt.has_value());
  EXPECT_DOUBLE_EQ(*s.time.dt, 1e-6);
}

TEST(SceneOverrides, SetReplacesValuesOfEveryKind) {
  const SceneDef s = parseScene(kFullScene, kFile,
                                {"projectile.velocity=[0,-20]", "bed.seed=3", "time.end=0.05",
                                 "bodies.0.vx=2", "bodies[1].vy=-0.5", "projectile.x=0.1",
                                 "name=other", "time.dt=1e-7", "bed.size={kind: mono}"});
  EXPECT_EQ(s.projectiles[0].velocity, (std::array<double, 2>{0.0, -20.0}));
  EXPECT_EQ(s.bed.seed, 3u);
  EXPECT_DOUBLE_EQ(s.time.end, 0.05);
  EXPECT_DOUBLE_EQ(s.bodies[0].vx, 2.0);
  EXPECT_DOUBLE_EQ(s.bodies[1].vy, -0.5);
  EXPECT_DOUBLE_EQ(s.bodies[1].vx, -1.0);  // the rest of the entry is kept
  EXPECT_DOUBLE_EQ(*s.projectiles[0].x, 0.1);
  EXPECT_EQ(s.projectiles[0].rotation, RotationKind::kLocked);
  EXPECT_EQ(s.name, "other");
  EXPECT_DOUBLE_EQ(*s.time.dt, 1e-7);
  EXPECT_EQ(s.bed.size.kind, SizeKind::kMono);
  EXPECT_TRUE(s.bed.size.diameters.empty());
}

TEST(SceneOverrides, SetCreatesMissingSectionsAndLaterOnesWin) {
  const SceneDef s = parseScene("name: a\n", kFile,
                                {"output.frames.interval=1e-3", "contact.friction=0.1",
                                 "contact.friction=0.2", "time.dt=auto"});
  EXPECT_TRUE(s.output.frames.present);
  EXPECT_DOUBLE_EQ(s.output.frames.interval, 1e-3);
  EXPECT_FALSE(s.output.movie.present);
  EXPECT_DOUBLE_EQ(s.contact.friction, 0.2);
  EXPECT_FALSE(s.time.dt.has_value());
}

// --set KEY=null removes KEY, as if the file never had it: frames and movie are then off,
// an optional value is unset and a number takes its default. A null on a path that is
// absent creates nothing on the way.
TEST(SceneOverrides, SetNullRemovesTheKey) {
  const std::string scene =
      "output:\n  frames: {interval: 1e-3, width: 640}\n  movie: {fps: 24, interval: 2e-3}\n"
      "projectile: {x: 0.1}\ntime: {end: 0.03}\n";
  const SceneDef off = parseScene(scene, kFile, {"output.frames=null", "output.movie=~"});
  EXPECT_FALSE(off.output.frames.present);
  EXPECT_FALSE(off.output.movie.present);
  EXPECT_EQ(writeScene(off).find("frames"), std::string::npos);
  EXPECT_EQ(writeScene(off).find("movie"), std::string::npos);
  const SceneDef unset = parseScene(scene, kFile, {"projectile.x=null", "time.end=NULL",
                                                   "output.movie.interval=Null"});
  EXPECT_FALSE(unset.projectiles.at(0).x.has_value());
  EXPECT_DOUBLE_EQ(unset.time.end, TimeDef{}.end);
  EXPECT_TRUE(unset.output.movie.present);
  EXPECT_FALSE(unset.output.movie.interval.has_value());
  EXPECT_EQ(unset.output.frames.width, 640);
  // Nothing to remove: no section is created on the way, and a later --set turns it on again.
  const SceneDef none = parseScene("name: a\n", kFile, {"output.frames.camera=null"});
  EXPECT_FALSE(none.output.frames.present);
  const SceneDef again =
      parseScene(scene, kFile, {"output.frames=null", "output.frames.interval=5e-3"});
  EXPECT_TRUE(again.output.frames.present);
  EXPECT_EQ(again.output.frames.width, 1920);
  EXPECT_DOUBLE_EQ(again.output.frames.interval, 5e-3);
  // An empty VALUE is not null: a number still refuses it.
  EXPECT_NE(errorOf(scene, {"time.end="}).find("got nothing"), std::string::npos);
}

TEST(SceneOverrides, SetChangesTheLookOfFramesAndMovie) {
  // What `crater render RUN_DIR --set ...` relies on: every look key is reachable by --set.
  const SceneDef s = parseScene(kFullScene, kFile,
                                {"output.frames.colormap=magma", "output.frames.force_chains=true",
                                 "output.frames.camera.mode=window",
                                 "output.frames.camera.window=[0.01, 0.1, 0.05, 0.13]",
                                 "output.movie.camera={mode: follow, width: 0.04}",
                                 "output.frames.colour_scale=log", "output.frames.fringe_value=80",
                                 "output.frames.camera.splash=1.5"});
  EXPECT_EQ(s.output.frames.colour_scale, "log");
  EXPECT_EQ(s.output.frames.fringe_value, 80.0);
  EXPECT_EQ(s.output.frames.camera.splash, 1.5);
  EXPECT_EQ(s.output.movie.colour_scale, "linear");
  EXPECT_EQ(s.output.frames.colormap, "magma");
  EXPECT_TRUE(s.output.frames.force_chains);
  EXPECT_EQ(s.output.frames.camera.mode, "window");
  EXPECT_EQ(s.output.frames.camera.window, (std::array<double, 4>{0.01, 0.1, 0.05, 0.13}));
  EXPECT_EQ(s.output.movie.camera.mode, "follow");
  EXPECT_DOUBLE_EQ(s.output.movie.camera.width, 0.04);
  EXPECT_EQ(s.output.movie.colormap, "auto");  // each section keeps its own look
  EXPECT_FALSE(s.output.movie.force_chains);
}

// Wall flags, and integers written as integral floats (`1e4`), reach the scene through
// --set as they do from a file: a flag in any of YAML's spellings, a count, seed or image
// size taken when its value is integral, and written back as the integer it is.
TEST(SceneOverrides, SetTakesWallFlagsAndIntegersWrittenAsFloats) {
  const SceneDef s = parseScene(kBox + "walls: {left: true, top: false}\nbed: {count: 100}\n", kFile,
                                {"walls.top=true", "walls.left=false", "walls.right=off",
                                 "bed.count=1e4", "bed.seed=1e3", "output.frames.width=1.28e3",
                                 "output.movie.height=7.2e2"});
  EXPECT_TRUE(s.walls.top);
  EXPECT_FALSE(s.walls.left);
  EXPECT_FALSE(s.walls.right);
  EXPECT_TRUE(s.walls.bottom);  // untouched: the default
  EXPECT_EQ(s.bed.count, 10000);
  EXPECT_EQ(s.bed.seed, 1000u);
  EXPECT_EQ(s.output.frames.width, 1280);
  EXPECT_EQ(s.output.movie.height, 720);
  const std::string text = writeScene(s);
  EXPECT_NE(text.find("count: 10000\n"), std::string::npos) << text;
  EXPECT_NE(text.find("seed: 1000\n"), std::string::npos) << text;
  SceneDef back = parseScene(text, kFile);
  back.source_path = s.source_path;
  EXPECT_EQ(back, s) << text;
  // The same values with a fraction are refused (the rows "--set fractional ..." of
  // kBadCases give the messages).
  for (const char* bad : {"bed.count=1.5e0", "bed.count=1e4.5", "bed.seed=2.5", "output.frames.width=1.281e3"}) {
    EXPECT_THROW(parseScene(kBox + "bed: {count: 100}\n", kFile, {bad}), InputError) << bad;
  }
}

TEST(SceneOverrides, SetAddressesOneProjectileOfAList) {
  const SceneDef s = parseScene("projectile: [{x: 0.01}, {x: 0.02}]\n", kFile,
                                {"projectile[1].x=0.5", "projectile.0.omega=3"});
  EXPECT_DOUBLE_EQ(*s.projectiles[0].x, 0.01);
  EXPECT_DOUBLE_EQ(s.projectiles[0].omega, 3.0);
  EXPECT_DOUBLE_EQ(*s.projectiles[1].x, 0.5);
  // Scripts that always write projectile[0] work on a single projectile map too.
  const SceneDef one = parseScene("projectile: {x: 0.01}\n", kFile, {"projectile[0].x=0.2"});
  EXPECT_DOUBLE_EQ(*one.projectiles[0].x, 0.2);
}

TEST(SceneOverrides, FileLinesStillPointIntoTheFile) {
  // A --set elsewhere must not change where messages about the file's own nodes point.
  const std::string message = errorOf("time: {end: 1}\ncontact:\n  kn: -1\n", {"time.end=2"});
  EXPECT_NE(message.find("scenes/a.yaml:3:7: contact.kn"), std::string::npos) << message;
}

/// A scene with every field away from its default, so a field the writer forgets shows.
SceneDef fullScene() {
  SceneDef s;
  s.name = "full.round-trip_1";
  s.thickness = 2.0e-3;
  s.gravity = {0.1, -9.80665};
  // The Hertz law's keys are not written under linear: their defaults (hertz_scene_test.cpp
  // round-trips them).
  s.contact = {3.3e6, 0.3, 0.9, 0.45, FrictionCapKind::kTotal, false, DampingKind::kLammps, 2.5e5, 5.0e4,
               6.3e10, 0.24, ContactModelKind::kLinear};
  s.domain = {true, 0.3, 0.7};
  s.walls = {false, true, false, true, 0.2, 0.35, 1.0e7};
  s.bed.present = true;
  s.bed.size = {SizeKind::kDiscrete, 1.1e-3, 0.9e-3, 2.2e-3, 1.6e-3, 0.3e-3, {1.0e-3, 1.5e-3, 2.0e-3},
                {0.2, 0.3, 0.5}};
  s.bed.density = 2650.0;
  s.bed.count = 1234;
  s.bed.seed = 9876543210123ull;
  s.bed.preparation = PreparationKind::kBallistic;
  s.bed.settle_energy = 3.0e-7;
  s.bed.settle_max_time = 0.1;
  s.bed.cache = false;
  ProjectileDef p;
  p.diameter = 1.0e-2;
  p.density = 7850.0;
  p.velocity = {1.5, -35.0};
  p.omega = 12.5;
  p.rotation = RotationKind::kDriven;
  p.x = 0.15;
  p.y = 0.6;
  p.gap = 1.0e-3;
  p.stop_speed = 0.02;
  p.stop_hold = 5.0e-3;
  p.stop_depth_change = 0.02;
  p.stop_depth_window = 4.0e-3;
  p.end_at_stop = false;
  s.projectiles = {p};
  s.bodies = {{0.01, 0.02, 1.0e-3, 2400.0, 0.5, -0.25, 3.0, true, RotationKind::kLocked, ""},
              {0.1 / 3.0, 0.02, 2.0e-3, 1000.0, 0.0, 0.0, 0.0, false, RotationKind::kFree, ""}};
  s.time = {0.03, 1.0e-7, 0.05, IntegratorKind::kSymplecticEuler, 0.25, std::nullopt};  // impact_speed: hertz only
  s.output.interval = 2.0e-4;
  s.output.states = false;
  s.output.frames = {true, 1.0e-3, 640,  480, "photoelastic", "inferno", "log",
                     true, 250.0, {"window", std::array<double, 4>{0.01, 0.02, 0.05, 0.04}, 0.03, 0.75}};
  s.output.movie = {true,      60.0,     1280, 720, 5.0e-4, "speed",
                    "cividis", "linear", true, std::nullopt, {"follow", std::nullopt, 0.025, 0.5}};
  s.source_path = "round-trip.yaml";
  return s;
}

TEST(SceneWriter, RoundTripOfAFullSceneIsExact) {
  const SceneDef s = fullScene();
  const std::string text = writeScene(s);
  const SceneDef back = parseScene(text, "round-trip.yaml");
  EXPECT_EQ(back, s) << text;
  EXPECT_EQ(writeScene(back), text);
  EXPECT_DOUBLE_EQ(back.bodies[1].x, 0.1 / 3.0);  // 17 significant digits survive
}

TEST(SceneWriter, RoundTripOfSeveralProjectilesAndDefaults) {
  SceneDef s = fullScene();
  ProjectileDef second;
  second.x = 0.05;
  s.projectiles.push_back(second);
  EXPECT_EQ(parseScene(writeScene(s), "round-trip.yaml"), s);
  SceneDef defaults;
  defaults.source_path = "d.yaml";
  EXPECT_EQ(parseScene(writeScene(defaults), "d.yaml"), defaults);
}

TEST(SceneWriter, LeavesOutWhatIsNotSet) {
  const std::string text = writeScene(parseScene("name: a\n", kFile));
  EXPECT_NE(text.find("dt: auto"), std::string::npos) << text;
  EXPECT_NE(text.find("kn: 2500000"), std::string::npos) << text;
  for (const char* absent : {"domain", "walls", "bed", "projectile", "bodies", "frames", "movie"}) {
    EXPECT_EQ(text.find(absent), std::string::npos) << absent << " in\n" << text;
  }
}

TEST(SceneWriter, WritesTheParsedExampleBackEqual) {
  const SceneDef s = parseScene(kFullScene, kFile);
  EXPECT_EQ(parseScene(writeScene(s), kFile), s);
}

TEST(SceneFile, ReadsAFileAndNamesAMissingOne) {
  const auto path = std::filesystem::temp_directory_path() / "crater_scene_reader_test.yaml";
  {
    std::ofstream file(path);
    file << "name: from-file\ncontact: {friction: 0.3}\n";
  }
  const SceneDef s = readScene(path.string(), {"contact.friction=0.4"});
  EXPECT_EQ(s.name, "from-file");
  EXPECT_DOUBLE_EQ(s.contact.friction, 0.4);
  EXPECT_EQ(s.source_path, path.string());
  {
    std::ofstream file(path);
    file << "contact: {friction: -1}\n";
  }
  try {
    readScene(path.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":1:21: contact.friction"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
  try {
    readScene(path.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no such scene file"), std::string::npos);
  }
}

TEST(NumberText, ShortestExactAndReadableByYaml11) {
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(2500.0), "2500");
  EXPECT_EQ(formatNumber(1.0e-5), "1.0e-05");
  EXPECT_EQ(formatNumber(-9.81), "-9.81");
  for (const double x : {1.0 / 3.0, 2.0 / 7.0, 6.02214076e23, 5e-324, -1.7976931348623157e308}) {
    EXPECT_EQ(parseNumber(formatNumber(x)), x) << formatNumber(x);
  }
  EXPECT_FALSE(parseNumber("1.5x").has_value());
  EXPECT_FALSE(parseNumber("").has_value());
  EXPECT_EQ(parseNumber("+2"), 2.0);
  EXPECT_EQ(parseInteger("1e5"), 100000);
  EXPECT_FALSE(parseInteger("1.5").has_value());
  EXPECT_EQ(parseUnsigned("18446744073709551615"), 18446744073709551615ull);
  EXPECT_FALSE(parseUnsigned("-3").has_value());
}

TEST(DidYouMean, SuggestsOnlyCloseKeys) {
  EXPECT_EQ(editDistance("contct", "contact"), 1u);
  EXPECT_EQ(editDistance("radisu", "radius"), 1u);  // a swap counts once
  EXPECT_EQ(editDistance("", "abc"), 3u);
  const std::vector<std::string_view> keys{"diameter", "density", "dt_fraction", "dt"};
  EXPECT_EQ(closestMatch("diamter", keys), "diameter");
  EXPECT_EQ(closestMatch("DENSITY", keys), "density");
  EXPECT_EQ(closestMatch("dt_frac", keys), "dt_fraction");
  EXPECT_FALSE(closestMatch("zebra", keys).has_value());
}

}  // namespace
}  // namespace crater
