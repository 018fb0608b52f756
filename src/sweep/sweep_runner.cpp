#include "sweep/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <nlohmann/json.hpp>

#include "bed/bed_preparation.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "run/material_laws.hpp"
#include "run/simulation.hpp"
#include "run/world_setup.hpp"
#include "sweep/run_record.hpp"
#include "sweep/sweep_progress.hpp"
#include "sweep/work_pool.hpp"

namespace crater {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Every size-th entry from `rank` on.
std::vector<std::size_t> share(const std::vector<std::size_t>& all, int rank, int size) {
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(rank); i < all.size(); i += static_cast<std::size_t>(size)) {
    mine.push_back(all[i]);
  }
  return mine;
}

std::filesystem::path cacheDir(const SweepOptions& options) {
  return options.bed_cache_dir.empty() ? defaultBedCacheDir() : options.bed_cache_dir;
}

/// Prepares (or finds in the cache) the beds of `first_runs`; throws Interrupted.
void prepareBeds(const RunPlan& plan, const std::vector<std::size_t>& first_runs,
                 const SweepOptions& options, SweepProgress& progress) {
  std::atomic<std::size_t> ready{0};
  runWorkPool(first_runs.size(), options.jobs, [&](std::size_t i) {
    const SceneDef& scene = plan.runs[first_runs[i]].scene;
    const PreparedBed bed = prepareBed(scene.bed, bedConfigFor(scene, worldConfigFor(scene)), scene.domain.width,
                                       cacheDir(options), [&](double, double) {
                                         if (options.interrupted && options.interrupted()) {
                                           throw Interrupted("interrupted while preparing a bed");
                                         }
                                       });
    char text[160];
    std::snprintf(text, sizeof text, "bed %zu/%zu ready (%zu grains, seed %llu, %s %.1f s)",
                  ++ready, first_runs.size(), bed.grains.size(),
                  static_cast<unsigned long long>(scene.bed.seed),
                  bed.from_cache ? "from the cache, made in" : "prepared in", bed.preparation_wall_s);
    progress.note(text);
  });
}

/// Runs one planned run into its folder, or with `resume` continues it from the checkpoint
/// a stopped sweep left there (bit-identical to a run never stopped); returns its status.
std::string runOne(const PlannedRun& run, const std::filesystem::path& folder, bool resume,
                   const SweepOptions& options) {
  RunOptions run_options;
  run_options.out_dir = folder;
  run_options.bed_cache_dir = options.bed_cache_dir;
  run_options.resolved_scene_yaml = run.scene_yaml;
  run_options.quiet = true;
  run_options.interrupted = options.interrupted;
  run_options.resume = resume;
  try {
    if (run_options.resume) {
      try {
        return runSimulation(run.scene, run_options).status;
      } catch (const InputError&) {
        run_options.resume = false;  // a checkpoint this build cannot read: start again
      }
    }
    std::error_code error;
    std::filesystem::remove_all(folder, error);  // killed before its first checkpoint, or a bad one
    return runSimulation(run.scene, run_options).status;
  } catch (const Interrupted&) {
    return "interrupted";
  } catch (const InputError& e) {
    // A value only the world can check (a step above its limit): the run fails, the sweep goes on.
    std::filesystem::create_directories(folder);
    writeFileAtomically(folder / "summary.json",
                        nlohmann::json{{"status", "failed"}, {"message", e.what()}}.dump(2) + "\n");
    return "failed";
  }
}

}  // namespace

SweepResult runSweep(const RunPlan& plan, const SweepOptions& options, SweepCommunicator& comm) {
  const auto start = Clock::now();
  SweepResult result;
  result.total = plan.runs.size();
  std::filesystem::create_directories(options.out_dir / "runs");

  std::vector<std::size_t> pending, fresh;  // fresh: pending runs that start from their bed
  std::vector<bool> resumes(plan.runs.size(), false);
  for (const PlannedRun& run : plan.runs) {
    const std::filesystem::path folder = runFolder(options.out_dir, run);
    if (runIsComplete(folder, run)) continue;
    pending.push_back(run.index);
    resumes[run.index] = runCanResume(folder, run);
    if (!resumes[run.index]) fresh.push_back(run.index);
  }
  result.skipped = plan.runs.size() - pending.size();
  comm.barrier();  // every rank has looked before any run starts

  const std::vector<std::size_t> mine = share(pending, comm.rank(), comm.size());
  const std::string prefix =
      comm.size() > 1 ? "sweep [rank " + std::to_string(comm.rank()) + "/" + std::to_string(comm.size()) + "]"
                      : "sweep";
  SweepProgress progress(prefix, mine.size() + (comm.rank() == 0 ? result.skipped : 0),
                         comm.rank() == 0 ? result.skipped : 0, options.quiet);
  if (comm.rank() == 0 && !options.quiet) {
    progress.note(std::to_string(plan.runs.size()) + " runs, " + std::to_string(result.skipped) +
                  " complete already, " + std::to_string(pending.size()) + " to run (" +
                  std::to_string(pending.size() - fresh.size()) + " from their checkpoints) on " +
                  std::to_string(comm.size()) + " process(es) x " + std::to_string(options.jobs) + " job(s)");
  }

  int exit_code = 0;
  try {
    // A run that continues from its checkpoint needs no bed.
    prepareBeds(plan, share(firstRunOfEachBed(plan, fresh), comm.rank(), comm.size()), options, progress);
  } catch (const Interrupted&) {
    exit_code = 130;
  }
  comm.barrier();  // every bed is in the cache before any run loads one

  if (exit_code == 0) {
    std::vector<double> work(mine.size());
    double total_work = 0.0;
    for (std::size_t i = 0; i < mine.size(); ++i) {
      work[i] = plannedWork(plan.runs[mine[i]].scene);
      total_work = work[i] > 0.0 && total_work >= 0.0 ? total_work + work[i] : -1.0;
    }
    progress.startRuns(total_work > 0.0 ? total_work : 0.0);
    runWorkPool(mine.size(), options.jobs, [&](std::size_t i) {
      if (options.interrupted && options.interrupted()) return;
      const PlannedRun& run = plan.runs[mine[i]];
      progress.started();
      const auto run_start = Clock::now();
      const std::string status = runOne(run, runFolder(options.out_dir, run), resumes[run.index], options);
      progress.finished(run.name, status, since(run_start), work[i]);
    });
    result.ran = mine.size();
    result.failed = progress.failed();
    if (options.interrupted && options.interrupted()) exit_code = 130;
    else if (result.failed > 0) exit_code = 3;
  }

  // Rows: each rank those it ran, rank 0 also the skipped ones; rank 0 puts them in order.
  std::vector<std::string> rows;
  for (std::size_t k : mine) {
    rows.push_back(std::to_string(k) + "\t" + tableRow(runFolder(options.out_dir, plan.runs[k]), plan.runs[k]));
  }
  if (comm.rank() == 0) {
    std::vector<bool> is_pending(plan.runs.size(), false);
    for (std::size_t k : pending) is_pending[k] = true;
    for (const PlannedRun& run : plan.runs) {
      if (!is_pending[run.index]) {
        rows.push_back(std::to_string(run.index) + "\t" + tableRow(runFolder(options.out_dir, run), run));
      }
    }
  }
  const std::vector<std::string> gathered = comm.gatherToRoot(rows);
  if (comm.rank() == 0) {
    std::map<std::size_t, std::string> ordered;
    for (const std::string& row : gathered) {
      const std::size_t tab = row.find('\t');
      ordered[std::stoul(row.substr(0, tab))] = row.substr(tab + 1);
    }
    std::string table = tableHeader(plan.columns) + "\n";
    for (const PlannedRun& run : plan.runs) {
      // A run no rank reported (it was never started: interrupted) is still pending.
      table += (ordered.count(run.index) ? ordered[run.index]
                                          : tableRow(runFolder(options.out_dir, run), run)) +
               "\n";
    }
    result.table = options.out_dir / "sweep.csv";
    writeFileAtomically(result.table, table);
  }
  result.exit_code = comm.maxOverRanks(exit_code);
  result.wall_s = since(start);
  return result;
}

}  // namespace crater
