// crater export RUN_DIR [--state T|start|final] --format csv|lammps-data|lammps-dump
// [--out FILE] [--grains]: one stored state of a run as a packing file that LAMMPS, OVITO
// or Crater's own bed.file reads (packing_file.hpp). Written atomically.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/packing_file.hpp"
#include "io/state_store.hpp"
#include "run/scene_world.hpp"
#include "scene/number_text.hpp"
#include "scene/scene_reader.hpp"

namespace crater {
namespace {

constexpr const char* kHelp =
    "crater export RUN_DIR [--state T|start|final] --format csv|lammps-data|lammps-dump\n"
    "              [--out FILE] [--grains]\n\n"
    "Writes one stored state of a run (states/) as a packing file:\n"
    "  csv          id,kind,x,y,vx,vy,omega,radius (final_state.csv's header; bed.format: csv)\n"
    "  lammps-data  read_data file, atom_style sphere (id type diameter density x y z, and\n"
    "               Velocities); density makes each sphere's mass Crater's disk mass\n"
    "  lammps-dump  dump custom frame: id type x y z radius vx vy omegaz (LAMMPS, OVITO)\n"
    "LAMMPS types: 1 grain, 2 projectile, 3 body; z = 0. Numbers have 17 digits, so a\n"
    "file read back as bed.file gives the same bodies bit for bit.\n\n"
    "  --state T      the stored state at time T [s] (nearest, within half of output.interval);\n"
    "                 final (default): the last stored state; start: the run's start rebuilt\n"
    "                 from its scene.yaml in full precision (the bed from the cache), while\n"
    "                 stored states keep velocities and radii in single precision\n"
    "  --out FILE     default RUN_DIR/packing.csv, .data or .dump\n"
    "  --grains       the grains only (a bed to give to another scene's bed.file)\n";

/// The stored state --state names: its path and index.
std::size_t pickState(const std::vector<std::filesystem::path>& states, const std::string& which,
                      double interval) {
  if (which == "final") return states.size() - 1;
  const std::optional<double> time = parseNumber(which);
  if (!time || !std::isfinite(*time)) {
    throw InputError("--state must be a time [s], start or final, got '" + which + "'");
  }
  std::size_t best = 0;
  double best_gap = INFINITY, first = 0, last = 0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const double t = readState(states[k]).time;
    if (k == 0) first = t;
    last = t;
    if (std::abs(t - *time) < best_gap) {
      best_gap = std::abs(t - *time);
      best = k;
    }
  }
  if (best_gap > 0.5 * interval) {
    throw InputError("--state " + which + ": no stored state within " + formatNumber(0.5 * interval) +
                     " s of it (the states go from " + formatNumber(first) + " to " +
                     formatNumber(last) + " s every " + formatNumber(interval) + " s)");
  }
  return best;
}

/// Each body's density [kg/m^3], for `bodies` in id order: ids are given to the bed's
/// grains, then to bodies[...] in order, then to the projectiles (buildSceneWorld), so the
/// k-th of each kind is the k-th of the scene's list.
void setDensities(std::vector<PackedBody>& bodies, const SceneDef& scene) {
  std::size_t body = 0, projectile = 0;
  for (PackedBody& p : bodies) {
    p.density = scene.bed.density;
    if (p.kind == BodyKind::kBody && body < scene.bodies.size()) {
      p.density = scene.bodies[body++].density;
    } else if (p.kind == BodyKind::kProjectile && projectile < scene.projectiles.size()) {
      p.density = scene.projectiles[projectile++].density;
    }
  }
}

/// The bodies of a stored state, in id order.
std::vector<PackedBody> stateBodies(const Snapshot& s) {
  std::vector<PackedBody> bodies;
  for (std::size_t k = 0; k < s.size(); ++k) {
    bodies.push_back({.id = s.id[k], .kind = s.kind[k], .x = s.x[k], .y = s.y[k], .vx = s.vx[k],
                      .vy = s.vy[k], .omega = s.omega[k], .radius = s.radius[k]});
  }
  std::sort(bodies.begin(), bodies.end(),
            [](const PackedBody& a, const PackedBody& b) { return a.id < b.id; });
  return bodies;
}

/// The run's start rebuilt from its scene.yaml in full double precision (stored states keep
/// velocities and radii as floats): the bed from the cache, or prepared again to the same
/// bits, and the projectiles placed as the run placed them. Checked against the stored
/// state at t = 0, whose positions are doubles: a bed file edited since the run, or another
/// version's bed preparation, would rebuild another start.
std::vector<PackedBody> startBodies(const SceneDef& scene, const std::filesystem::path& run_dir) {
  const SceneWorld built = buildSceneWorld(scene, {}, false);
  const World& world = *built.world;
  const Particles& p = world.particles();
  std::vector<PackedBody> bodies;
  for (std::uint32_t id = 0; id < p.size(); ++id) {
    const std::uint32_t k = world.indexOf(id);
    bodies.push_back({.id = id, .kind = p.kind[k], .x = p.x[k], .y = p.y[k], .vx = p.vx[k],
                      .vy = p.vy[k], .omega = p.omega[k], .radius = p.radius[k]});
  }
  const std::vector<std::filesystem::path> states = listStates(run_dir);
  if (states.empty()) return bodies;
  const std::vector<PackedBody> stored = stateBodies(readState(states.front()));
  const bool same = stored.size() == bodies.size() &&
                    std::equal(stored.begin(), stored.end(), bodies.begin(),
                               [](const PackedBody& a, const PackedBody& b) {
                                 return a.id == b.id && a.x == b.x && a.y == b.y;
                               });
  if (!same) {
    throw InputError(run_dir.string() + ": the start rebuilt from scene.yaml is not the run's " +
                     "stored first state (its bed file or the bed preparation changed since the " +
                     "run); export the stored state with --state 0");
  }
  return bodies;
}

const char* extensionOf(PackingFormat format) {
  switch (format) {
    case PackingFormat::kCsv: return "csv";
    case PackingFormat::kLammpsData: return "data";
    default: return "dump";
  }
}

}  // namespace

int exportCommand(int argc, char** argv) {
  const CommandLine line = parseCommandLine(argc, argv, 2, {"--state", "--format", "--out"},
                                            {"--help", "--grains"});
  if (line.has("--help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (line.positional.size() != 1) throw InputError("crater export takes one run folder");
  const auto format_name = line.value("--format");
  if (!format_name) throw InputError("crater export needs --format csv, lammps-data or lammps-dump");
  const PackingFormat format = packingFormatNamed(*format_name);
  const std::filesystem::path run_dir = line.positional[0];
  const std::filesystem::path scene_path = run_dir / "scene.yaml";
  std::error_code error;
  if (!std::filesystem::is_regular_file(scene_path, error)) {
    throw InputError(run_dir.string() + ": not a run folder (it has no scene.yaml)");
  }
  const SceneDef scene = readScene(scene_path.string());
  const std::string which = line.value("--state").value_or("final");
  std::vector<PackedBody> bodies;
  double time = 0.0;
  std::string source = "the run's start, rebuilt from its scene.yaml";
  if (which == "start") {
    bodies = startBodies(scene, run_dir);
  } else {
    const std::vector<std::filesystem::path> states = listStates(run_dir);
    if (states.empty()) {
      throw InputError(run_dir.string() + ": no stored states (the run was made with "
                       "output.states: false, or did not get to its first output)");
    }
    const std::size_t index = pickState(states, which, scene.output.interval);
    const Snapshot s = readState(states[index]);
    bodies = stateBodies(s);
    time = s.time;
    source = "stored state " + std::to_string(index) + " of " + std::to_string(states.size());
  }
  setDensities(bodies, scene);
  if (line.has("--grains")) {
    std::erase_if(bodies, [](const PackedBody& p) { return p.kind != BodyKind::kGrain; });
  }
  PackingFrame frame;
  frame.width = scene.domain.present ? scene.domain.width : 0.0;
  frame.height = scene.domain.present ? scene.domain.height : 0.0;
  frame.thickness = scene.thickness;
  frame.density = scene.bed.density;
  frame.time = time;
  const std::filesystem::path out =
      line.value("--out").value_or((run_dir / (std::string("packing.") + extensionOf(format))).string());
  writeFileAtomically(out, formatPacking(bodies, format, frame));
  std::printf("%s: %zu bodies at t = %s s (%s)\n", out.string().c_str(), bodies.size(),
              formatNumber(time).c_str(), source.c_str());
  return 0;
}

}  // namespace crater
