// One sweep, start to finish, on one process or on every rank of an MPI job:
//   1. find the runs not complete yet (resuming: a run whose summary.json says "done" for
//      the planned scene is skipped);
//   2. prepare each distinct bed they need once (no two jobs ever prepare the same bed): one
//      process just before the first run that needs it, the ranks of an MPI job all of
//      them, shared out, before any run starts;
//   3. run them, `jobs` at a time per process, ranks taking every size-th pending run (a
//      run whose bed cannot be prepared fails, and the sweep goes on);
//   4. gather the rows on rank 0, which writes OUT/sweep.csv (rank 0 also rewrites it
//      each time one of its runs ends, with that run's row).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>

#include "sweep/run_plan.hpp"
#include "sweep/sweep_communicator.hpp"

namespace crater {

struct SweepOptions {
  std::filesystem::path out_dir;        ///< OUT: sweep.csv, runs/, plots/
  std::filesystem::path bed_cache_dir;  ///< empty: defaultBedCacheDir()
  int jobs = 1;                         ///< runs at once in this process
  bool quiet = false;
  std::function<bool()> interrupted;    ///< SIGINT/SIGTERM: no new runs, running ones stop
};

struct SweepResult {
  int exit_code = 0;          ///< 0 all done, 3 a run failed, 130 interrupted (every rank)
  std::size_t total = 0;      ///< runs in the plan
  std::size_t skipped = 0;    ///< complete before this sweep started
  std::size_t ran = 0;        ///< started and ended by this process (not those a signal kept from starting)
  std::size_t failed = 0;     ///< of those, ended but not done
  std::size_t interrupted = 0;  ///< of those, stopped by a signal: still to do
  double wall_s = 0.0;        ///< this process, beds included [s]
  std::filesystem::path table;  ///< OUT/sweep.csv (rank 0)
};

SweepResult runSweep(const RunPlan& plan, const SweepOptions& options, SweepCommunicator& comm);

}  // namespace crater
