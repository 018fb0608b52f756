// crater.run(): a scene run into a run folder by runSimulation, as `crater run` runs it:
// the same outputs (frames and movie through the media sink where the renderer is built),
// progress on stderr unless quiet, and Ctrl-C or SIGTERM handled as the CLI handles them
// (the step in progress finished, a checkpoint written, the outputs closed).
#include <pybind11/stl.h>

#include <atomic>
#include <csignal>
#include <filesystem>

#include "core/errors.hpp"
#include "python/bindings.hpp"
#include "run/simulation.hpp"
#include "scene/scene_reader.hpp"
#ifdef CRATER_HAVE_RENDER
#include "render/media_sink.hpp"
#endif

namespace crater::python {
namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void onRunSignal(int) { g_interrupted.store(true); }

/// SIGINT and SIGTERM caught for the length of a run (on Python's main thread only), then
/// Python's own handlers back.
class RunSignals {
 public:
  explicit RunSignals(bool install) : installed_(install) {
    g_interrupted.store(false);
    if (!installed_) return;
    old_int_ = std::signal(SIGINT, onRunSignal);
    old_term_ = std::signal(SIGTERM, onRunSignal);
  }
  ~RunSignals() {
    if (!installed_) return;
    std::signal(SIGINT, old_int_);
    std::signal(SIGTERM, old_term_);
  }
  RunSignals(const RunSignals&) = delete;
  RunSignals& operator=(const RunSignals&) = delete;

 private:
  bool installed_;
  void (*old_int_)(int) = SIG_DFL;
  void (*old_term_)(int) = SIG_DFL;
};

py::dict runScene(const PyScene& scene, const std::string& out, int threads, bool quiet,
                  bool resume, bool handle_signals, const std::string& bed_cache) {
  if (threads < 1 || threads > 1024) throw py::value_error("threads: give 1 to 1024");
  RunOptions options;
  options.out_dir = out;
  options.bed_cache_dir = bed_cache;
  options.resolved_scene_yaml = writeScene(scene.def);
  options.quiet = quiet;
  options.resume = resume;
  options.threads = threads;
  options.interrupted = [] { return g_interrupted.load(std::memory_order_relaxed); };
  const OutputDef& output = scene.def.output;
  if (output.frames.present || output.movie.present) {
#ifdef CRATER_HAVE_RENDER
    if (auto sink = makeMediaSink(output, options.out_dir)) options.sinks.push_back(std::move(sink));
#else
    throw InputError("output.frames / output.movie: this crater module was built without the renderer");
#endif
  }
  RunResult result;
  {
    RunSignals signals(handle_signals);
    py::gil_scoped_release release;
    result = runSimulation(scene.def, options);
  }
  py::dict d;
  d["status"] = result.status;
  d["exit_code"] = result.exit_code;
  d["message"] = result.message;
  d["state_hash"] = result.state_hash;
  d["out"] = options.out_dir.string();
  return d;
}

}  // namespace

void bindRun(py::module_& m) {
  m.def("_run", &runScene, py::arg("scene"), py::arg("out"), py::arg("threads") = 1,
        py::arg("quiet") = true, py::arg("resume") = false, py::arg("handle_signals") = false,
        py::arg("bed_cache") = std::string(),
        "runSimulation into the folder `out`; the result as a dict (crater.run wraps it)");
  m.def("_scene_yaml_of", [](const PyScene& s) { return writeScene(s.def); });
}

}  // namespace crater::python
