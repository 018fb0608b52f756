#include "run/simulation.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "analysis/projectile_tracker.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "run/progress.hpp"
#include "run/projectile_summary.hpp"
#include "run/run_checkpoint.hpp"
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

// The world to step: the scene's, started, or the checkpoint's, restored.
SceneWorld startWorld(const SceneDef& scene, RunOptions& options,
                      std::optional<RunCheckpoint>& checkpoint) {
  if (!checkpoint) {
    SceneWorld built = buildSceneWorld(scene, options.bed_cache_dir, options.quiet,
                                       options.interrupted, options.threads);
    built.world->start();  // InputError here (dt above the limit) leaves nothing written
    return built;
  }
  SceneWorld built;
  WorldConfig config = worldConfigFor(scene);
  config.threads = options.threads;
  built.world = std::make_unique<World>(config);
  built.world->restore(std::move(checkpoint->world));
  built.projectile_ids = checkpoint->projectile_ids;
  built.surface_y = checkpoint->surface_y;
  built.bed_json = checkpoint->bed_json;
  return built;
}

std::optional<RunCheckpoint> checkpointToResume(const RunOptions& options) {
  if (!options.resume) return std::nullopt;
  std::optional<RunCheckpoint> checkpoint = readCheckpoint(checkpointPath(options.out_dir));
  if (!checkpoint) {
    throw InputError(options.out_dir.string() + " holds no checkpoint.bin to resume from (a run "
                     "that finished removes it; start the run again instead)");
  }
  if (checkpoint->scene_yaml != options.resolved_scene_yaml) {
    throw InputError(checkpointPath(options.out_dir).string() +
                     " was written for another scene than the one given: resume with "
                     "`crater run --resume RUN_DIR`, which reads RUN_DIR/scene.yaml, and no --set");
  }
  if (checkpoint->sinks.size() != options.sinks.size()) {
    throw InputError(checkpointPath(options.out_dir).string() +
                     ": the checkpoint's frame and movie outputs do not match this build's");
  }
  return checkpoint;
}

}  // namespace

RunResult runSimulation(const SceneDef& scene, RunOptions& options) {
  const auto wall_start = Clock::now();
  std::optional<RunCheckpoint> resumed = checkpointToResume(options);
  SceneWorld built = startWorld(scene, options, resumed);
  World& world = *built.world;
  const StepChoice step = world.timeStep();

  std::filesystem::create_directories(options.out_dir);
  if (!resumed) writeFileAtomically(options.out_dir / "scene.yaml", options.resolved_scene_yaml);
  std::optional<std::uint32_t> projectile;
  if (!built.projectile_ids.empty()) projectile = built.projectile_ids.front();
  RunOutputs outputs(options.out_dir, projectile, scene.output.states,
                     resumed ? std::optional(resumed->outputs) : std::nullopt);
  std::optional<ProjectileTracker> tracker;
  if (projectile) {
    const ProjectileDef& def = scene.projectiles.front();
    tracker.emplace(def.diameter, built.surface_y, restCriteriaFor(def));
    if (resumed) tracker->restore(resumed->tracker);
  }
  RunLoopState loop = resumed ? resumed->loop : RunLoopState{};
  if (resumed) {
    ++loop.resumes;
    for (std::size_t k = 0; k < options.sinks.size(); ++k) options.sinks[k]->resume(resumed->sinks[k]);
  }

  RunResult result{"done", 0, "", 0};
  auto record = [&] {
    loop.energy = world.energy();
    const EnergyReport& e = loop.energy;
    // The scale of the balance: all the energy that has moved through the system.
    loop.energy_scale = std::max(loop.energy_scale, e.kinetic + e.rotational + e.elastic +
                                                        e.dissipated_normal + e.dissipated_friction +
                                                        std::abs(e.external_work));
    loop.last_residual = loop.energy_scale > 0 ? std::abs(e.residual) / loop.energy_scale : 0.0;
    loop.worst_residual = std::max(loop.worst_residual, loop.last_residual);
    outputs.record(world, e, loop.last_residual);
    loop.last_recorded_step = world.steps();
  };
  auto observe = [&] {
    if (!tracker) return;
    // motion(), not particles(): the latter would do advance()'s pending half-kick at once.
    const World::Motion m = world.motion(world.indexOf(*projectile));
    tracker->observe(world.time(), m.x, m.y, m.vx, m.vy, m.contact_force > 0.0);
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

  const std::filesystem::path checkpoint_file = checkpointPath(options.out_dir);
  const CheckpointDef& every = scene.output.checkpoint;
  Clock::time_point loop_start = Clock::now(), last_checkpoint_wall = loop_start;
  double checkpoint_time = std::numeric_limits<double>::quiet_NaN();
  auto saveCheckpoint = [&] {
    RunCheckpoint c;
    c.scene_yaml = options.resolved_scene_yaml;
    c.world = world.exportState();
    c.projectile_ids = built.projectile_ids;
    c.surface_y = built.surface_y;
    c.bed_json = built.bed_json;
    c.has_tracker = tracker.has_value();
    if (tracker) c.tracker = tracker->state();
    c.outputs = outputs.checkpoint();
    for (auto& sink : options.sinks) c.sinks.push_back(sink->checkpoint());
    const auto now = Clock::now();
    c.loop = loop;
    c.loop.wall_before_s += seconds(wall_start, now);
    c.loop.loop_wall_before_s += seconds(loop_start, now);
    writeCheckpoint(checkpoint_file, c);
    last_checkpoint_wall = now;
    checkpoint_time = world.time();
  };
  auto checkpointDue = [&] {
    if (every.interval > 0.0 &&
        world.time() >= static_cast<double>(loop.next_checkpoint) * every.interval - 0.5 * world.dt()) {
      ++loop.next_checkpoint;
      return true;
    }
    return every.wall_interval > 0.0 && seconds(last_checkpoint_wall, Clock::now()) >= every.wall_interval;
  };
  auto keptCheckpoint = [&] {
    if (std::isnan(checkpoint_time)) return std::string(" (no checkpoint was written)");
    return " (the last good checkpoint, t = " + std::to_string(checkpoint_time) + " s, is kept in " +
           checkpoint_file.string() + ")";
  };
  auto outputFailure = [&](const std::exception& e) {
    result = {"failed", 2,
              std::string("writing the outputs failed: ") + e.what() + keptCheckpoint() +
                  "; free the space or fix the cause, then continue with crater run --resume " +
                  options.out_dir.string(),
              0};
  };

  const double interval = scene.output.interval;
  const double t_end = scene.time.end;
  const bool stop_at_rest = projectile && scene.projectiles.front().end_at_stop;
  Progress progress("run " + scene.name, options.quiet);
  try {
    if (!resumed) {
      record();
      observe();
      feedSinks();
      saveCheckpoint();
    } else {
      checkpoint_time = world.time();
    }
    // Step until the end time (to within a part of a step), or the projectile's rest.
    while (world.time() < t_end - 0.5 * world.dt()) {
      world.advance();
      observe();
      if (world.time() >= static_cast<double>(loop.next_output) * interval - 0.5 * world.dt()) {
        record();
        ++loop.next_output;
      }
      if (!options.sinks.empty()) feedSinks();
      progress.update(world.time(), t_end, world.steps());
      if (stop_at_rest && tracker->atRest()) break;
      if (options.interrupted && options.interrupted()) {
        result = {"interrupted", 130, "interrupted by a signal", 0};
        saveCheckpoint();
        break;
      }
      if (checkpointDue()) saveCheckpoint();
    }
    if (result.status == "done" && world.steps() != loop.last_recorded_step) record();
  } catch (const NumericalFailure& failure) {
    result = {"failed", 3, failure.what() + keptCheckpoint(), 0};
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    outputFailure(e);
  }
  progress.done();
  const auto loop_end = Clock::now();
  // Close every output even when one fails (a full disk): each is complete or absent.
  auto closing = [&](auto&& close) {
    try {
      close();
    } catch (const std::runtime_error& e) {
      if (result.exit_code == 0 || result.exit_code == 130) outputFailure(e);
    }
  };
  for (auto& sink : options.sinks) closing([&] { sink->finish(); });
  closing([&] { outputs.finish(world); });
  result.state_hash = world.stateHash();

  const double loop_s = loop.loop_wall_before_s + seconds(loop_start, loop_end);
  const auto steps = world.steps();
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
  summary["integrator"] = std::string(nameOf(scene.time.integrator));
  // The threads asked for (--threads) and those that ran the body-pair loop at the last step.
  summary["threads"] = options.threads;
  summary["pair_threads"] = world.pairThreads();
  summary["steps"] = steps;
  summary["sim_time"] = world.time();
  summary["wall_time_s"] = loop.wall_before_s + seconds(wall_start, Clock::now());
  summary["run_wall_time_s"] = loop_s;
  summary["resumes"] = loop.resumes;
  summary["particle_steps_per_s"] =
      loop_s > 0 ? static_cast<double>(steps) * static_cast<double>(world.particles().size()) / loop_s : 0.0;
  summary["energy_balance_residual"] = loop.last_residual;
  summary["energy_balance_residual_max"] = loop.worst_residual;
  summary["max_overlap_ratio"] = world.maxOverlapRatio();
  summary["neighbour_builds"] = {{"small", world.neighbours().stats().small_builds},
                                 {"partial", world.neighbours().stats().partial_builds},
                                 {"large", world.neighbours().stats().large_builds}};
  summary["states_written"] = outputs.statesWritten();
  summary["state_hash"] = std::to_string(result.state_hash);
  const EnergyReport& energy = loop.energy;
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
    summary["projectile"] = projectileSummary(tracker->finish(world.time(), p.x[k], p.y[k]));
  }
  closing([&] { writeFileAtomically(options.out_dir / "summary.json", summary.dump(2) + "\n"); });
  if (result.status == "done") {
    // A finished run needs nothing to resume from.
    std::error_code ignored;
    std::filesystem::remove(checkpoint_file, ignored);
    for (auto& sink : options.sinks) sink->discardResumeData();
  }
  return result;
}

}  // namespace crater
