#include "sweep/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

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

/// The beds a sweep prepares (or finds in the cache): each once, under a lock of its own, so
/// that a job whose run needs a bed another job is making waits for it instead of making it
/// again. A bed not listed (the run continues from its checkpoint) is left to the run.
class SweepBeds {
 public:
  /// `first_runs`: the first run of each bed to prepare (firstRunOfEachBed).
  SweepBeds(const RunPlan& plan, const std::vector<std::size_t>& first_runs, const SweepOptions& options,
            SweepProgress& progress)
      : options_(options), progress_(progress) {
    for (std::size_t k : first_runs) beds_.try_emplace(plan.runs[k].bed_key);
  }

  /// Makes the bed of `run` ready in the cache unless it is already; throws Interrupted, or
  /// std::runtime_error with the message of a preparation that failed (once per bed: the
  /// bed's later runs get the same message without trying again).
  void prepareFor(const PlannedRun& run) {
    const auto bed = beds_.find(run.bed_key);
    if (bed == beds_.end()) return;
    const std::lock_guard lock(bed->second.mutex);
    if (!bed->second.error.empty()) throw std::runtime_error(bed->second.error);
    if (bed->second.ready) return;
    try {
      prepare(run);
    } catch (const Interrupted&) {
      throw;
    } catch (const std::exception& e) {
      bed->second.error = std::string("its bed could not be prepared: ") + e.what();
      throw std::runtime_error(bed->second.error);
    }
    bed->second.ready = true;
  }

 private:
  struct Bed {
    std::mutex mutex;
    bool ready = false;
    std::string error;  ///< why its preparation failed
  };

  /// Prepares the bed of `run`, or loads it from the cache. While it settles (never for a
  /// cached bed), a note names the run and the settling's state at once and then every
  /// kNoteEvery_s of wall time, so that a bed of minutes is not a silent log.
  void prepare(const PlannedRun& run) {
    const SceneDef& scene = run.scene;
    const auto start = Clock::now();
    double next_note_s = 0.0;
    const auto settling = [&](double t, double ratio) {
      if (options_.interrupted && options_.interrupted()) throw Interrupted("interrupted while preparing a bed");
      const double wall_s = since(start);
      if (wall_s < next_note_s) return;
      next_note_s = wall_s + kNoteEvery_s;
      char text[200];
      std::snprintf(text, sizeof text, "bed of %s (seed %llu): settling, t = %.3g s, KE/(m g d) = %.2e, %s so far",
                    run.name.c_str(), static_cast<unsigned long long>(scene.bed.seed), t, ratio,
                    formatDuration(wall_s).c_str());
      progress_.note(text);
    };
    const PreparedBed bed = prepareBed(scene.bed, bedConfigFor(scene, worldConfigFor(scene)), scene.domain.width,
                                       cacheDir(options_), settling);
    char text[160];
    std::snprintf(text, sizeof text, "bed %zu/%zu ready (%zu grains, seed %llu, %s %.1f s)",
                  ++ready_, beds_.size(), bed.grains.size(),
                  static_cast<unsigned long long>(scene.bed.seed),
                  bed.from_cache ? "from the cache, made in" : "prepared in", bed.preparation_wall_s);
    progress_.note(text);
  }

  static constexpr double kNoteEvery_s = 60.0;
  const SweepOptions& options_;
  SweepProgress& progress_;
  std::map<std::string, Bed> beds_;  ///< by bed key; no entry is added once jobs run
  std::atomic<std::size_t> ready_{0};
};

/// Writes the summary of a run that could not run, with `message`; returns its status.
std::string failRun(const std::filesystem::path& folder, const std::string& message) {
  std::filesystem::create_directories(folder);
  writeFileAtomically(folder / "summary.json",
                      nlohmann::json{{"status", "failed"}, {"message", message}}.dump(2) + "\n");
  return "failed";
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
    return failRun(folder, e.what());
  }
}

/// The bed of `run` unless it continues from its checkpoint (`resume`), then the run;
/// returns its status. A bed that cannot be prepared fails the run; a signal while it is
/// prepared leaves the run pending.
std::string prepareAndRun(const PlannedRun& run, const std::filesystem::path& folder, bool resume, SweepBeds& beds,
                          const SweepOptions& options) {
  try {
    if (!resume) beds.prepareFor(run);
  } catch (const Interrupted&) {
    return "interrupted";
  } catch (const std::runtime_error& e) {
    return failRun(folder, e.what());
  }
  return runOne(run, folder, resume, options);
}

/// Each planned run's table row, in plan order, read from its folder ("pending" without a
/// summary).
std::vector<std::string> tableRowsFromFolders(const RunPlan& plan, const std::filesystem::path& out_dir) {
  std::vector<std::string> rows;
  rows.reserve(plan.runs.size());
  for (const PlannedRun& run : plan.runs) rows.push_back(tableRow(runFolder(out_dir, run), run));
  return rows;
}

/// OUT/sweep.csv's text: the header, then `rows` (one per planned run, in plan order).
std::string sweepTable(const RunPlan& plan, const std::vector<std::string>& rows) {
  std::string table = tableHeader(plan.columns) + "\n";
  for (const std::string& row : rows) table += row + "\n";
  return table;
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

  // One process prepares each bed just before the first run that needs it, so that a stopped
  // sweep leaves finished runs rather than beds no run has used. The ranks of an MPI sweep
  // share out the beds and prepare them all before any run starts, since one rank's run may
  // need a bed another rank makes. A run that continues from its checkpoint needs no bed.
  // A bed another rank made is then loaded from the cache; one it could not make is tried
  // once more here, and its runs on this rank fail with that error.
  const bool beds_first = comm.size() > 1;
  const std::vector<std::size_t> bed_runs = firstRunOfEachBed(plan, fresh);
  SweepBeds beds(plan, bed_runs, options, progress);
  int exit_code = 0;
  if (beds_first) {
    const std::vector<std::size_t> my_beds = share(bed_runs, comm.rank(), comm.size());
    try {
      runWorkPool(my_beds.size(), options.jobs, [&](std::size_t i) {
        try {
          beds.prepareFor(plan.runs[my_beds[i]]);
        } catch (const Interrupted&) {
          throw;
        } catch (const std::runtime_error&) {
          // Kept with the bed: its runs on this rank fail with it.
        }
      });
    } catch (const Interrupted&) {
      exit_code = 130;
    }
    comm.barrier();  // every bed is in the cache before any run loads one
  }

  if (exit_code == 0) {
    std::vector<double> work(mine.size());
    double total_work = 0.0;
    for (std::size_t i = 0; i < mine.size(); ++i) {
      work[i] = plannedWork(plan.runs[mine[i]].scene);
      total_work = work[i] > 0.0 && total_work >= 0.0 ? total_work + work[i] : -1.0;
    }
    progress.startRuns(total_work > 0.0 ? total_work : 0.0);
    // Rank 0 rewrites the table each time one of its runs ends, with that run's row read
    // again from its folder, so a sweep killed outright (SIGKILL, a lost machine) leaves a
    // table as current as its folders (under MPI, the other ranks' rows come at the end).
    std::mutex table_mutex;
    std::vector<std::string> live_rows;
    if (comm.rank() == 0) live_rows = tableRowsFromFolders(plan, options.out_dir);
    runWorkPool(mine.size(), options.jobs, [&](std::size_t i) {
      if (options.interrupted && options.interrupted()) return;
      const PlannedRun& run = plan.runs[mine[i]];
      const auto run_start = Clock::now();
      progress.started();
      const std::string status = prepareAndRun(run, runFolder(options.out_dir, run), resumes[run.index], beds, options);
      progress.finished(run.name, status, since(run_start), work[i]);
      if (comm.rank() == 0) {
        std::string row = tableRow(runFolder(options.out_dir, run), run);
        const std::lock_guard lock(table_mutex);
        live_rows[run.index] = std::move(row);
        writeFileAtomically(options.out_dir / "sweep.csv", sweepTable(plan, live_rows));
      }
    });
    result.ran = progress.ran();
    result.failed = progress.failed();
    result.interrupted = progress.interrupted();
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
    // A run no rank reported (it was never started: interrupted) is read from its folder.
    std::vector<std::string> final_rows;
    for (const PlannedRun& run : plan.runs) {
      const auto row = ordered.find(run.index);
      final_rows.push_back(row != ordered.end() ? row->second : tableRow(runFolder(options.out_dir, run), run));
    }
    result.table = options.out_dir / "sweep.csv";
    writeFileAtomically(result.table, sweepTable(plan, final_rows));
  }
  result.exit_code = comm.maxOverRanks(exit_code);
  result.wall_s = since(start);
  return result;
}

}  // namespace crater
