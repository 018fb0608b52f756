#include "run/simulation.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "analysis/free_surface.hpp"
#include "analysis/projectile_tracker.hpp"
#include "bed/bed_preparation.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "run/progress.hpp"
#include "run/run_outputs.hpp"
#include "run/world_setup.hpp"

#ifndef CRATER_VERSION
#define CRATER_VERSION "0.0.0"
#endif

namespace crater {
namespace {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

Json bedJson(const PreparedBed& bed, std::size_t count) {
  return Json{{"grains", count},
              {"packing_fraction", bed.packing_fraction},
              {"surface_height", bed.surface_height},
              {"settle_time", bed.settle_time},
              {"settle_steps", bed.settle_steps},
              {"kinetic_ratio", bed.kinetic_ratio},
              {"softening", bed.softening},
              {"soft_steps", bed.soft_steps},
              {"ramp_steps", bed.ramp_steps},
              {"preparation_wall_s", bed.preparation_wall_s},
              {"from_cache", bed.from_cache},
              {"cache_file", bed.cache_file}};
}

// Places a projectile whose x or y the scene left open: x the middle of the box, y just
// above the free surface near x (lowest point `gap` above it).
BodySpec projectileSpec(const ProjectileDef& def, const SceneDef& scene,
                        const std::vector<BedGrain>& grains, double& surface_y) {
  const double r = 0.5 * def.diameter;
  BodySpec s;
  s.radius = r;
  s.density = def.density;
  s.vx = def.velocity[0];
  s.vy = def.velocity[1];
  s.omega = def.omega;
  s.rotation = rotationModeFor(def.rotation);
  s.kind = BodyKind::kProjectile;
  s.x = def.x.value_or(scene.domain.present ? 0.5 * scene.domain.width : 0.0);
  surface_y = std::numeric_limits<double>::quiet_NaN();
  if (!grains.empty()) {
    std::vector<double> gx, gy, gr;
    for (const BedGrain& g : grains) {
      gx.push_back(g.x);
      gy.push_back(g.y);
      gr.push_back(g.radius);
    }
    // Over the projectile's width and a few grains more, so a dip does not fool it.
    const double mean_d = 2.0 * gr[gr.size() / 2];
    surface_y = freeSurfaceHeight(gx, gy, gr, s.x, std::max(r, 5.0 * mean_d));
  }
  const double floor_y = std::isfinite(surface_y) ? surface_y : 0.0;
  if (def.y) {
    s.y = *def.y;
  } else {
    // `gap` above the surface, and above every grain that stands proud of it under the
    // projectile: the lowest height at which it would touch each grain, plus gap.
    s.y = floor_y + def.gap + r;
    for (const BedGrain& g : grains) {
      const double reach = r + g.radius, dx = g.x - s.x;
      if (std::abs(dx) < reach) s.y = std::max(s.y, g.y + std::sqrt(reach * reach - dx * dx) + def.gap);
    }
  }
  for (const BedGrain& g : grains) {
    const double reach = r + g.radius;
    if ((g.x - s.x) * (g.x - s.x) + (g.y - s.y) * (g.y - s.y) < reach * reach) {
      throw InputError("projectile.y = " + std::to_string(s.y) +
                       " m puts the projectile inside the bed (the surface near x is at " +
                       std::to_string(floor_y) + " m): leave projectile.y out to place it just "
                       "above the surface");
    }
  }
  return s;
}

}  // namespace

SceneWorld buildSceneWorld(const SceneDef& scene, const std::filesystem::path& bed_cache_dir,
                           bool quiet, const std::function<bool()>& interrupted) {
  SceneWorld out;
  const WorldConfig config = worldConfigFor(scene);
  PreparedBed bed;
  if (scene.bed.present) {
    Progress progress("preparing bed", quiet);
    bed = prepareBed(scene.bed, config, scene.domain.width,
                     bed_cache_dir.empty() ? defaultBedCacheDir() : bed_cache_dir,
                     [&](double t, double ratio) {
                       if (interrupted && interrupted()) {
                         throw Interrupted("interrupted while preparing the bed; nothing was written");
                       }
                       char text[96];
                       std::snprintf(text, sizeof text, "settling, t = %.3g s, KE/(m g d) = %.2e", t, ratio);
                       progress.note(text);
                     });
    progress.done();
    out.bed_json = bedJson(bed, bed.grains.size()).dump();
  } else {
    out.bed_json = "null";
  }
  out.world = std::make_unique<World>(config);
  World& world = *out.world;
  for (const BedGrain& g : bed.grains) {
    world.add({.x = g.x, .y = g.y, .vx = g.vx, .vy = g.vy, .omega = g.omega, .radius = g.radius,
               .density = bed.density, .kind = BodyKind::kGrain});
  }
  for (const BodyDef& b : scene.bodies) world.add(bodySpecFor(b));
  out.surface_y = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < scene.projectiles.size(); ++k) {
    double surface = 0.0;
    const BodySpec spec = projectileSpec(scene.projectiles[k], scene, bed.grains, surface);
    if (k == 0) out.surface_y = surface;
    out.projectile_ids.push_back(world.add(spec));
  }
  return out;
}

RunResult runSimulation(const SceneDef& scene, RunOptions& options) {
  const auto wall_start = Clock::now();
  SceneWorld built =
      buildSceneWorld(scene, options.bed_cache_dir, options.quiet, options.interrupted);
  World& world = *built.world;
  world.start();  // InputError here (dt above the limit) leaves nothing written
  const StepChoice step = world.timeStep();

  std::filesystem::create_directories(options.out_dir);
  writeFileAtomically(options.out_dir / "scene.yaml", options.resolved_scene_yaml);
  std::optional<std::uint32_t> projectile;
  if (!built.projectile_ids.empty()) projectile = built.projectile_ids.front();
  RunOutputs outputs(options.out_dir, projectile, scene.output.states);
  std::optional<ProjectileTracker> tracker;
  double projectile_radius = 0.0;
  if (projectile) {
    const ProjectileDef& def = scene.projectiles.front();
    projectile_radius = 0.5 * def.diameter;
    tracker.emplace(projectile_radius, built.surface_y, def.stop_speed, def.stop_hold);
  }

  RunResult result{"done", 0, "", 0};
  double energy_scale = 0.0, worst_residual = 0.0, last_residual = 0.0;
  EnergyReport energy;
  std::int64_t last_recorded_step = -1;
  auto record = [&] {
    energy = world.energy();
    // The scale of the balance: all the energy that has moved through the system.
    energy_scale = std::max(energy_scale, energy.kinetic + energy.rotational + energy.elastic +
                                              energy.dissipated_normal + energy.dissipated_friction +
                                              std::abs(energy.external_work));
    last_residual = energy_scale > 0 ? std::abs(energy.residual) / energy_scale : 0.0;
    worst_residual = std::max(worst_residual, last_residual);
    outputs.record(world, energy, last_residual);
    last_recorded_step = world.steps();
  };
  auto observe = [&] {
    if (!tracker) return;
    const Particles& p = world.particles();
    const std::uint32_t k = world.indexOf(*projectile);
    tracker->observe(world.time(), p.x[k], p.y[k], p.vx[k], p.vy[k], p.contact_force[k] > 0.0);
  };
  auto feedSinks = [&] {
    std::optional<Snapshot> shot;
    for (auto& sink : options.sinks) {
      if (world.time() + 0.5 * world.dt() >= sink->nextTime()) {  // the step nearest its time
        if (!shot) shot = world.snapshot();
        sink->record(*shot);
      }
    }
  };

  const double interval = scene.output.interval;
  const double t_end = scene.time.end;
  const bool stop_at_rest = projectile && scene.projectiles.front().end_at_stop;
  Progress progress("run " + scene.name, options.quiet);
  const auto loop_start = Clock::now();
  const std::int64_t steps_before = world.steps();
  try {
    record();
    observe();
    feedSinks();
    std::int64_t next_output = 1;
    // Step until the end time (to within a part of a step), or the projectile's rest.
    while (world.time() < t_end - 0.5 * world.dt()) {
      world.step();
      observe();
      if (world.time() >= static_cast<double>(next_output) * interval - 0.5 * world.dt()) {
        record();
        ++next_output;
      }
      if (!options.sinks.empty()) feedSinks();
      progress.update(world.time(), t_end, world.steps());
      if (stop_at_rest && tracker->atRest()) break;
      if (options.interrupted && options.interrupted()) {
        result = {"interrupted", 130, "interrupted by a signal", 0};
        break;
      }
    }
    if (result.status == "done" && world.steps() != last_recorded_step) record();
  } catch (const NumericalFailure& failure) {
    result = {"failed", 3, failure.what(), 0};
  }
  progress.done();
  const auto loop_end = Clock::now();
  for (auto& sink : options.sinks) sink->finish();
  outputs.finish(world);
  result.state_hash = world.stateHash();

  const double loop_s = seconds(loop_start, loop_end);
  const auto steps = world.steps() - steps_before;
  Json summary;
  summary["crater_version"] = CRATER_VERSION;
  summary["scene"] = scene.name;
  summary["scene_file"] = scene.source_path;
  summary["status"] = result.status;
  if (!result.message.empty()) summary["message"] = result.message;
  summary["n_particles"] = world.particles().size();
  summary["dt"] = world.dt();
  summary["dt_limit"] = step.limit;
  summary["contact_time"] = step.contact_time;
  summary["integrator"] = scene.time.integrator;
  summary["steps"] = steps;
  summary["sim_time"] = world.time();
  summary["wall_time_s"] = seconds(wall_start, Clock::now());
  summary["run_wall_time_s"] = loop_s;
  summary["particle_steps_per_s"] =
      loop_s > 0 ? static_cast<double>(steps) * static_cast<double>(world.particles().size()) / loop_s : 0.0;
  summary["energy_balance_residual"] = last_residual;
  summary["energy_balance_residual_max"] = worst_residual;
  summary["max_overlap_ratio"] = world.maxOverlapRatio();
  summary["neighbour_builds"] = {{"small", world.neighbours().stats().small_builds},
                                 {"large", world.neighbours().stats().large_builds}};
  summary["states_written"] = outputs.statesWritten();
  summary["state_hash"] = std::to_string(result.state_hash);
  summary["energy"] = {{"kinetic", energy.kinetic},
                       {"rotational", energy.rotational},
                       {"elastic", energy.elastic},
                       {"gravitational", energy.gravitational},
                       {"dissipated_normal", energy.dissipated_normal},
                       {"dissipated_friction", energy.dissipated_friction},
                       {"external_work", energy.external_work},
                       {"residual", energy.residual}};
  summary["bed"] = Json::parse(built.bed_json);
  if (tracker) {
    const Particles& p = world.particles();
    const std::uint32_t k = world.indexOf(*projectile);
    const ProjectileOutcome o = tracker->finish(world.time(), p.x[k], p.y[k]);
    summary["projectile"] = {{"impacted", o.impacted},     {"impact_time", o.impact_time},
                             {"impact_x", o.impact_x},     {"impact_speed", o.impact_speed},
                             {"surface_y", o.surface_y},   {"max_depth", o.max_depth},
                             {"final_depth", o.final_depth}, {"final_x_offset", o.final_x_offset},
                             {"stopped", o.stopped},       {"stop_time", o.stop_time}};
  }
  writeFileAtomically(options.out_dir / "summary.json", summary.dump(2) + "\n");
  return result;
}

}  // namespace crater
