// crater sweep SWEEP.yaml [--jobs N] [--out DIR] [--quiet]; under mpirun the runs are
// spread over the ranks (when this crater was built with MPI).
#include <atomic>
#include <csignal>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "scene/number_text.hpp"
#include "scene/sweep_reader.hpp"
#include "sweep/plot_call.hpp"
#include "sweep/run_plan.hpp"
#include "sweep/sweep_progress.hpp"
#include "sweep/sweep_runner.hpp"
#ifdef CRATER_HAVE_MPI
#include "mpi/mpi_communicator.hpp"
#endif

namespace crater {
namespace {

constexpr const char* kSweepHelp = R"(crater sweep SWEEP.yaml [--jobs N] [--out DIR] [--quiet]
mpirun -np N crater sweep SWEEP.yaml [--jobs N] [--out DIR]

Runs the cartesian product of the sweep file's values over its base scene (docs/sweeps.md):
the runs go N at a time (--jobs, default: the cores; 1 per rank under mpirun), and each
distinct bed is prepared once, just before the first run that needs it (under mpirun, all
before the runs). Runs whose summary.json says "done" for the same
scene are skipped, and a run stopped part-way continues from its checkpoint.bin (written
at its start, every output.checkpoint.wall_interval, default 300 s, and on Ctrl-C), so a
stopped or killed sweep resumes where it stopped. Writes DIR (default
runs/<sweep name>): runs/<run>/ (one run folder each), sweep.csv (every run's swept values
and summary, rewritten as each run ends), sweep.json (wall time, counts) and plots/ (PNG,
from scripts/plot_sweep.py).

exit codes: 0 done, 2 bad input, 3 a run failed (the others are in the table), 130 interrupted
)";

std::atomic<bool> g_interrupted{false};

extern "C" void onSweepSignal(int) { g_interrupted.store(true); }

int jobsOption(const CommandLine& line, int fallback) {
  const auto text = line.value("--jobs");
  if (!text) return fallback;
  const auto jobs = parseInteger(*text);
  if (!jobs || *jobs < 1 || *jobs > 1024) {
    throw InputError("--jobs: must be an integer in [1, 1024], got '" + *text + "'");
  }
  return static_cast<int>(*jobs);
}

void writeSweepFacts(const SweepResult& r, const std::filesystem::path& out, int ranks, int jobs) {
  const nlohmann::json facts{{"runs", r.total},
                             {"skipped", r.skipped},
                             {"ran_on_rank0", r.ran},
                             {"failed_on_rank0", r.failed},
                             {"interrupted_on_rank0", r.interrupted},
                             {"ranks", ranks},
                             {"jobs_per_rank", jobs},
                             {"wall_time_s", r.wall_s},
                             {"exit_code", r.exit_code}};
  writeFileAtomically(out / "sweep.json", facts.dump(2) + "\n");
}

}  // namespace

int sweepCommand(int argc, char** argv) {
  const CommandLine line = parseCommandLine(argc, argv, 2, {"--jobs", "--out"}, {"--quiet", "--help"});
  if (line.has("--help")) {
    std::fputs(kSweepHelp, stdout);
    return 0;
  }
  if (line.positional.size() != 1) throw InputError("crater sweep takes one sweep file (see crater sweep --help)");
  if (!line.sets.empty()) throw InputError("--set: give fixed values in the sweep file's 'set:' map");
  const SweepDef def = readSweep(line.positional[0]);
  const RunPlan plan = buildRunPlan(def);  // every run's scene checked before anything starts

  SweepOptions options;
  options.out_dir = line.value("--out").value_or("runs/" + def.name);
  options.quiet = line.has("--quiet");
  options.interrupted = [] { return g_interrupted.load(std::memory_order_relaxed); };
  std::signal(SIGINT, onSweepSignal);
  std::signal(SIGTERM, onSweepSignal);

  SweepResult result;
  int rank = 0, ranks = 1;
  bool distributed = false;
#ifdef CRATER_HAVE_MPI
  if (launchedByMpirun()) {
    distributed = true;
    MpiCommunicator comm;
    rank = comm.rank();
    ranks = comm.size();
    options.jobs = jobsOption(line, 1);
    try {
      result = runSweep(plan, options, comm);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "crater: sweep [rank %d]: error: %s\n", rank, e.what());
      comm.abort(1);
    }
  }
#endif
  if (!distributed) {
    options.jobs = jobsOption(line, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    SweepCommunicator single;
    result = runSweep(plan, options, single);
  }
  if (rank != 0) return result.exit_code;

  writeSweepFacts(result, options.out_dir, ranks, options.jobs);
  if (result.exit_code == 130) {
    std::fprintf(stderr, "crater: sweep interrupted; run it again to resume (table so far: %s)\n",
                 result.table.c_str());
    return 130;
  }
  const int plot_code = plotSweep(def, options.out_dir, options.quiet);
  if (!options.quiet) {
    std::printf("crater: sweep %s: %zu runs (%zu complete before), %s -> %s%s\n", def.name.c_str(),
                result.total, result.skipped, formatDuration(result.wall_s).c_str(),
                result.table.c_str(), plot_code == 0 && def.plot.kind != "none" ? " + plots/" : "");
  }
  return result.exit_code;
}

}  // namespace crater
