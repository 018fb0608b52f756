#include "run/run_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "run/projectile_summary.hpp"
#include "run/world_setup.hpp"

#ifndef CRATER_VERSION
#define CRATER_VERSION "0.0.0"
#endif

namespace crater {
namespace {

using Json = nlohmann::json;
using Clock = RunLoop::Clock;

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

std::optional<std::uint32_t> firstProjectile(const SceneWorld& built) {
  if (built.projectile_ids.empty()) return std::nullopt;
  return built.projectile_ids.front();
}

// The run folder with scene.yaml (a new run) and its tables, new or continued.
RunOutputs openRunFolder(const SceneDef& scene, const RunOptions& options,
                         std::optional<std::uint32_t> projectile,
                         const std::optional<RunCheckpoint>& resumed) {
  std::filesystem::create_directories(options.out_dir);
  if (!resumed) writeFileAtomically(options.out_dir / "scene.yaml", options.resolved_scene_yaml);
  return RunOutputs(options.out_dir, projectile, scene.output.states,
                    resumed ? std::optional(resumed->outputs) : std::nullopt);
}

std::optional<ProjectileTracker> trackerFor(const SceneDef& scene, const SceneWorld& built,
                                            const std::optional<RunCheckpoint>& resumed) {
  if (built.projectile_ids.empty()) return std::nullopt;
  const ProjectileDef& def = scene.projectiles.front();
  std::optional<ProjectileTracker> tracker(std::in_place, def.diameter, built.surface_y,
                                           restCriteriaFor(def));
  if (resumed) tracker->restore(resumed->tracker);
  return tracker;
}

Json energyJson(const EnergyReport& energy) {
  return {{"kinetic", energy.kinetic},
          {"rotational", energy.rotational},
          {"elastic", energy.elastic},
          {"gravitational", energy.gravitational},
          {"dissipated_normal", energy.dissipated_normal},
          {"dissipated_friction", energy.dissipated_friction},
          {"external_work", energy.external_work},
          {"residual", energy.residual}};
}

}  // namespace

RunLoop::RunLoop(const SceneDef& scene, RunOptions& options, std::optional<RunCheckpoint> resumed,
                 Clock::time_point wall_start)
    : scene_(scene),
      options_(options),
      wall_start_(wall_start),
      resumed_(resumed.has_value()),
      built_(startWorld(scene, options, resumed)),
      world_(*built_.world),
      step_choice_(world_.timeStep()),
      projectile_(firstProjectile(built_)),
      outputs_(openRunFolder(scene, options, projectile_, resumed)),
      tracker_(trackerFor(scene, built_, resumed)),
      loop_(resumed ? resumed->loop : RunLoopState{}),
      checkpoint_file_(checkpointPath(options.out_dir)),
      loop_start_(Clock::now()),
      last_checkpoint_wall_(loop_start_),
      checkpoint_time_(std::numeric_limits<double>::quiet_NaN()),
      progress_("run " + scene.name, options.quiet) {
  if (resumed) {
    ++loop_.resumes;
    for (std::size_t k = 0; k < options_.sinks.size(); ++k) options_.sinks[k]->resume(resumed->sinks[k]);
  }
}

RunResult RunLoop::run() {
  try {
    start();
    bool going = true;
    while (going && !endTimeReached()) going = step();
    // A run that ends between output times still gets a row of its last state.
    if (result_.status == "done" && world_.steps() != loop_.last_recorded_step) record();
  } catch (const NumericalFailure& failure) {
    result_ = {"failed", 3, failure.what() + keptCheckpoint(), 0};
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    outputFailure(e);
  }
  finish();
  return result_;
}

// A new run records t = 0 everywhere and checkpoints it; a resumed one starts where its
// checkpoint stood, which is then the last good one.
void RunLoop::start() {
  if (resumed_) {
    checkpoint_time_ = world_.time();
    return;
  }
  record();
  observe();
  feedSinks();
  saveCheckpoint();
}

bool RunLoop::step() {
  world_.advance();
  observe();
  if (outputDue()) {
    record();
    ++loop_.next_output;
  }
  if (!options_.sinks.empty()) feedSinks();
  progress_.update(world_.time(), scene_.time.end, world_.steps());
  if (stoppedAtRest()) return false;
  if (options_.interrupted && options_.interrupted()) {
    result_ = {"interrupted", 130, "interrupted by a signal", 0};
    saveCheckpoint();
    return false;
  }
  checkpointIfDue();
  return true;
}

// projectile.end_at_stop: the run ends once the tracker sees the projectile at rest.
bool RunLoop::stoppedAtRest() const {
  return tracker_ && scene_.projectiles.front().end_at_stop && tracker_->atRest();
}

// The end time, to within half a step.
bool RunLoop::endTimeReached() const { return world_.time() >= scene_.time.end - 0.5 * world_.dt(); }

// Row k is due at the step nearest k * output.interval.
bool RunLoop::outputDue() const {
  return world_.time() >=
         static_cast<double>(loop_.next_output) * scene_.output.interval - 0.5 * world_.dt();
}

void RunLoop::record() {
  loop_.energy = world_.energy();
  const EnergyReport& e = loop_.energy;
  // The scale of the balance: all the energy that has moved through the system.
  loop_.energy_scale = std::max(loop_.energy_scale, e.kinetic + e.rotational + e.elastic +
                                                        e.dissipated_normal + e.dissipated_friction +
                                                        std::abs(e.external_work));
  loop_.last_residual = loop_.energy_scale > 0 ? std::abs(e.residual) / loop_.energy_scale : 0.0;
  loop_.worst_residual = std::max(loop_.worst_residual, loop_.last_residual);
  outputs_.record(world_, e, loop_.last_residual);
  loop_.last_recorded_step = world_.steps();
}

void RunLoop::observe() {
  if (!tracker_) return;
  // motion(), not particles(): the latter would do advance()'s pending half-kick at once.
  const World::Motion m = world_.motion(world_.indexOf(*projectile_));
  tracker_->observe(world_.time(), m.x, m.y, m.vx, m.vy, m.contact_force > 0.0);
}

// Each sink takes the step nearest its next time; one snapshot serves them all.
void RunLoop::feedSinks() {
  std::optional<Snapshot> shot;
  for (auto& sink : options_.sinks) {
    if (world_.time() + 0.5 * world_.dt() >= sink->nextTime()) {
      if (!shot) shot = world_.snapshot();
      sink->record(*shot);
    }
  }
}

// Checkpoint k of simulated time is due at the step nearest k * checkpoint.interval; one of
// wall time when checkpoint.wall_interval has passed since the last.
void RunLoop::checkpointIfDue() {
  const CheckpointDef& every = scene_.output.checkpoint;
  if (every.interval > 0.0 &&
      world_.time() >= static_cast<double>(loop_.next_checkpoint) * every.interval - 0.5 * world_.dt()) {
    ++loop_.next_checkpoint;
    saveCheckpoint();
    return;
  }
  if (every.wall_interval > 0.0 && seconds(last_checkpoint_wall_, Clock::now()) >= every.wall_interval) {
    saveCheckpoint();
  }
}

void RunLoop::saveCheckpoint() {
  RunCheckpoint c;
  c.scene_yaml = options_.resolved_scene_yaml;
  c.world = world_.exportState();
  c.projectile_ids = built_.projectile_ids;
  c.surface_y = built_.surface_y;
  c.bed_json = built_.bed_json;
  c.has_tracker = tracker_.has_value();
  if (tracker_) c.tracker = tracker_->state();
  c.outputs = outputs_.checkpoint();
  for (auto& sink : options_.sinks) c.sinks.push_back(sink->checkpoint());
  const auto now = Clock::now();
  c.loop = loop_;
  c.loop.wall_before_s += seconds(wall_start_, now);
  c.loop.loop_wall_before_s += seconds(loop_start_, now);
  writeCheckpoint(checkpoint_file_, c);
  last_checkpoint_wall_ = now;
  checkpoint_time_ = world_.time();
}

// Closes every output, even after a failure, and writes summary.json; a finished run
// leaves nothing to resume from.
void RunLoop::finish() {
  progress_.done();
  const double loop_s = loop_.loop_wall_before_s + seconds(loop_start_, Clock::now());
  closeOutputs();
  result_.state_hash = world_.stateHash();
  const std::string text = summary(loop_s).dump(2) + "\n";
  closing([&] { writeFileAtomically(options_.out_dir / "summary.json", text); });
  if (result_.status == "done") discardResumeData();
}

// Each output is complete or absent, also when one of them cannot be written (a full disk).
void RunLoop::closeOutputs() {
  for (auto& sink : options_.sinks) closing([&] { sink->finish(); });
  closing([&] { outputs_.finish(world_); });
}

template <class Close>
void RunLoop::closing(Close&& close) {
  try {
    close();
  } catch (const std::runtime_error& e) {
    if (result_.exit_code == 0 || result_.exit_code == 130) outputFailure(e);
  }
}

void RunLoop::outputFailure(const std::exception& e) {
  result_ = {"failed", 2,
             std::string("writing the outputs failed: ") + e.what() + keptCheckpoint() +
                 "; free the space or fix the cause, then continue with crater run --resume " +
                 options_.out_dir.string(),
             0};
}

std::string RunLoop::keptCheckpoint() const {
  if (std::isnan(checkpoint_time_)) return " (no checkpoint was written)";
  return " (the last good checkpoint, t = " + std::to_string(checkpoint_time_) + " s, is kept in " +
         checkpoint_file_.string() + ")";
}

// summary.json (docs/run-folder.md). `loop_s`: wall time of the stepping over all sessions [s].
Json RunLoop::summary(double loop_s) const {
  const auto steps = world_.steps();
  const double n = static_cast<double>(world_.particles().size());
  Json summary;
  summary["crater_version"] = CRATER_VERSION;
  summary["scene"] = scene_.name;
  summary["scene_file"] = scene_.source_path;
  summary["status"] = result_.status;
  if (!result_.message.empty()) summary["message"] = result_.message;
  summary["n_particles"] = world_.particles().size();
  summary["dt"] = world_.dt();
  summary["dt_limit"] = step_choice_.limit;
  summary["contact_time"] = step_choice_.contact_time;
  summary["integrator"] = std::string(nameOf(scene_.time.integrator));
  // The threads asked for (--threads) and those that ran the body-pair loop at the last step.
  summary["threads"] = options_.threads;
  summary["pair_threads"] = world_.pairThreads();
  summary["steps"] = steps;
  summary["sim_time"] = world_.time();
  summary["wall_time_s"] = loop_.wall_before_s + seconds(wall_start_, Clock::now());
  summary["run_wall_time_s"] = loop_s;
  summary["resumes"] = loop_.resumes;
  summary["particle_steps_per_s"] = loop_s > 0 ? static_cast<double>(steps) * n / loop_s : 0.0;
  summary["energy_balance_residual"] = loop_.last_residual;
  summary["energy_balance_residual_max"] = loop_.worst_residual;
  summary["max_overlap_ratio"] = world_.maxOverlapRatio();
  const auto& builds = world_.neighbours().stats();
  summary["neighbour_builds"] = {{"small", builds.small_builds},
                                 {"partial", builds.partial_builds},
                                 {"large", builds.large_builds}};
  summary["states_written"] = outputs_.statesWritten();
  summary["state_hash"] = std::to_string(result_.state_hash);
  summary["energy"] = energyJson(loop_.energy);
  summary["bed"] = Json::parse(built_.bed_json);
  if (tracker_) {
    const Particles& p = world_.particles();
    const std::uint32_t k = world_.indexOf(*projectile_);
    summary["projectile"] = projectileSummary(tracker_->finish(world_.time(), p.x[k], p.y[k]));
  }
  return summary;
}

void RunLoop::discardResumeData() {
  std::error_code ignored;
  std::filesystem::remove(checkpoint_file_, ignored);
  for (auto& sink : options_.sinks) sink->discardResumeData();
}

}  // namespace crater
