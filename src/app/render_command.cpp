// crater render RUN_DIR [--out DIR] [--set KEY=VALUE]... [--sheet T1,T2,...] [--vtk] [--quiet]
// Pictures again from a run folder's stored states (states/state_*.bin), with the run's
// scene.yaml and any --set applied to it, without simulating again. One pass over the
// states, in time order, feeds whatever was asked: the media sink (frames, movie), the VTK
// writer, and the picking of the figure sheet's panels.
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/errors.hpp"
#include "scene/scene_reader.hpp"
#ifdef CRATER_HAVE_RENDER
#include "io/state_store.hpp"
#include "render/auto_camera.hpp"
#include "render/figure_sheet.hpp"
#include "render/media_sink.hpp"
#include "render/png_io.hpp"
#include "render/renderer.hpp"
#include "render/vtk_export.hpp"
#endif

namespace crater {
namespace {

constexpr const char* kRenderHelp =
    R"(crater render RUN_DIR [RUN_DIR2...] [--out DIR] [--set KEY=VALUE]... [--sheet T1,T2,...] [--vtk] [--quiet]

Draws a run again from its stored states (RUN_DIR/states/), without simulating again.
The look comes from RUN_DIR/scene.yaml with every --set applied, so --set changes it:
  --set output.frames.colour=photoelastic     force | speed | size | photoelastic
  --set output.frames.width=640 --set output.frames.height=360
  --set output.frames.colormap=inferno        viridis | inferno | magma | cividis | grey
                                              | auto (grey for photoelastic, else viridis)
  --set output.frames.fringe_value=200        photoelastic fringe value f_sigma [N/m]
  --set output.frames.colour_scale=log        linear | log (force: 0..99th percentile)
  --set output.frames.force_chains=true
  --set output.frames.camera.mode=follow      auto | domain | window | follow
                                              (auto: the run's window, camera_window.txt)
  --set output.frames.camera.window=[0.02,0.1,0.06,0.13]   (mode window) [m]
  --set output.movie.fps=24                   (output.movie.* likewise for the movie)
Writes into DIR (default RUN_DIR/render):
  frames/frame_00000.png...  the frames output.frames asks for (frame k from the stored
                             state nearest k * output.frames.interval)
  movie.mp4                  the movie output.movie asks for
With --sheet or --vtk, only these are written:
  --sheet T1,T2,...  sheet.png: one panel per time [s] (the stored state nearest it), side
                     by side, lettered (a), (b)..., on one colour scale and in the run's
                     auto window, drawn like output.frames (or output.movie when the
                     scene has only a movie); --set output.sheet.title='...' puts a
                     title above. With several run folders (RUN_DIR RUN_DIR2 ...), one
                     row per run, captioned with its omega (a spin study) or its name
  --vtk              vtk/bodies_00000.vtp... (one per stored state) and vtk/bodies.pvd,
                     the series ParaView and OVITO open
Progress goes to stderr unless --quiet.

exit codes: 0 done, 2 bad input (no run folder, no stored states, nothing asked for),
130 interrupted (the movie so far is closed properly)
)";

#ifdef CRATER_HAVE_RENDER

std::atomic<bool> g_render_interrupted{false};

extern "C" void onRenderSignal(int) { g_render_interrupted.store(true); }

/// "0,2.5e-3,0.01" -> {0, 0.0025, 0.01}: times [s], each a finite number >= 0.
std::vector<double> parseSheetTimes(const std::string& text) {
  std::vector<double> times;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    char* stop = nullptr;
    const double t = std::strtod(item.c_str(), &stop);
    if (item.empty() || stop != item.c_str() + item.size() || !std::isfinite(t) || t < 0.0) {
      throw InputError("--sheet: expected times in seconds separated by commas (e.g. --sheet " +
                       std::string("0,2e-3,5e-3)") + ", got '" + item + "' in '" + text + "'");
    }
    times.push_back(t);
    begin = end + 1;
  }
  return times;
}

/// Removes the files `prefix*suffix` of an earlier render in `dir`, so a render with fewer
/// frames or states leaves none of the old ones behind. Touches nothing else.
void removeOldOutputs(const std::filesystem::path& dir, const std::string& prefix,
                      const std::string& suffix) {
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) return;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.starts_with(prefix) && name.ends_with(suffix)) {
      std::filesystem::remove(entry.path());
    }
  }
}

/// The stored state nearest to each requested time, kept while the states stream by.
class SheetPicker {
 public:
  explicit SheetPicker(std::vector<double> times)
      : times_(std::move(times)),
        distance_(times_.size(), std::numeric_limits<double>::infinity()),
        picked_(times_.size()) {}

  void offer(const Snapshot& snapshot) {
    for (std::size_t k = 0; k < times_.size(); ++k) {
      const double d = std::abs(snapshot.time - times_[k]);
      if (d < distance_[k]) {
        distance_[k] = d;
        picked_[k] = snapshot;
      }
    }
  }
  const std::vector<double>& times() const { return times_; }
  const std::vector<Snapshot>& picked() const { return picked_; }

 private:
  std::vector<double> times_;
  std::vector<double> distance_;
  std::vector<Snapshot> picked_;
};

/// One line to stderr at most every second: which state, its time, how many are left.
class RenderProgress {
 public:
  RenderProgress(std::size_t total, bool quiet) : total_(total), quiet_(quiet) {}
  void update(std::size_t done, double time) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::seconds(1) && done != total_) return;
    last_ = now;
    std::fprintf(stderr, "render: state %zu/%zu (t = %.3f ms)\n", done, total_, time * 1.0e3);
  }

 private:
  std::size_t total_;
  bool quiet_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

/// A sheet's panels: the first run's picked states, then, for each further run folder given,
/// a row of its states nearest the same times, captioned with the projectile's omega where
/// the runs differ in it (a spin study), else with the folder's name.
struct SheetPanels {
  std::vector<Snapshot> snapshots;
  SheetOptions options;
};

SheetPanels sheetPanels(const SheetPicker& first, const SceneDef& scene, const CommandLine& line) {
  SheetPanels panels;
  panels.snapshots = first.picked();
  panels.options.title = scene.output.sheet.title;
  if (line.positional.size() == 1) return panels;
  std::vector<SceneDef> scenes{scene};
  std::vector<std::vector<Snapshot>> rows{first.picked()};
  for (std::size_t r = 1; r < line.positional.size(); ++r) {
    const std::filesystem::path dir = line.positional[r];
    scenes.push_back(readScene((dir / "scene.yaml").string(), line.sets));
    SheetPicker picker(first.times());
    const std::vector<std::filesystem::path> states = listStates(dir);
    if (states.empty()) throw InputError(dir.string() + ": no stored states for the sheet");
    for (const std::filesystem::path& state : states) picker.offer(readState(state));
    rows.push_back(picker.picked());
  }
  auto omega = [](const SceneDef& s) { return s.projectiles.empty() ? 0.0 : s.projectiles[0].omega; };
  bool same_omega = true;
  for (const SceneDef& s : scenes) same_omega = same_omega && omega(s) == omega(scenes[0]);
  panels.snapshots.clear();
  panels.options.columns = static_cast<int>(first.times().size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    char caption[96];
    if (same_omega) {
      std::snprintf(caption, sizeof caption, "%s, ",
                    std::filesystem::path(line.positional[r]).filename().string().c_str());
    } else {
      std::snprintf(caption, sizeof caption, "omega = %g rad/s, ", omega(scenes[r]));
    }
    for (const Snapshot& s : rows[r]) {
      panels.snapshots.push_back(s);
      panels.options.captions.push_back(caption);
    }
  }
  return panels;
}

std::size_t countFiles(const std::filesystem::path& dir, const std::string& suffix) {
  std::size_t n = 0;
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) return 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    n += entry.path().filename().string().ends_with(suffix) ? 1 : 0;
  }
  return n;
}

#endif  // CRATER_HAVE_RENDER

}  // namespace

int renderCommand(int argc, char** argv) {
  const CommandLine line =
      parseCommandLine(argc, argv, 2, {"--out", "--sheet"}, {"--vtk", "--quiet", "--help"});
  if (line.has("--help")) {
    std::fputs(kRenderHelp, stdout);
    return 0;
  }
#ifndef CRATER_HAVE_RENDER
  throw InputError(
      "crater render: this crater was built without the renderer (CRATER_WITH_RENDER=OFF)");
#else
  if (line.positional.empty() || (line.positional.size() > 1 && !line.value("--sheet"))) {
    throw InputError("crater render takes one run folder, or several with --sheet (one row "
                     "of panels each; see crater render --help)");
  }
  const std::filesystem::path run_dir = line.positional[0];
  std::error_code error;
  if (!std::filesystem::is_directory(run_dir, error)) {
    throw InputError(run_dir.string() +
                     ": no such run folder (make one with crater run SCENE.yaml)");
  }
  const std::filesystem::path scene_path = run_dir / "scene.yaml";
  if (!std::filesystem::is_regular_file(scene_path, error)) {
    throw InputError(run_dir.string() + ": not a run folder (it has no scene.yaml)");
  }
  const SceneDef scene = readScene(scene_path.string(), line.sets);
  const OutputDef& output = scene.output;

  std::optional<SheetPicker> sheet;
  if (const auto times = line.value("--sheet")) sheet.emplace(parseSheetTimes(*times));
  const bool vtk = line.has("--vtk");
  const bool media = !sheet && !vtk;
  if (media && !output.frames.present && !output.movie.present) {
    throw InputError(scene_path.string() +
                     " asks for neither frames nor a movie: set output.frames.* or "
                     "output.movie.* (e.g. --set output.frames.interval=2e-3, --set "
                     "output.movie.fps=30), or ask for --sheet T1,T2,... or --vtk");
  }
  const std::vector<std::filesystem::path> states = listStates(run_dir);
  if (states.empty()) {
    throw InputError(run_dir.string() + ": no stored states in " + (run_dir / "states").string() +
                     " (the run was made with output.states: false, or did not get to its "
                     "first output)");
  }
  const std::filesystem::path out_dir =
      line.value("--out").value_or((run_dir / "render").string());
  const bool quiet = line.has("--quiet");

  // Settings errors (an odd movie size, a bad camera) now, before any file is touched.
  const bool sheet_from_frames = output.frames.present || !output.movie.present;
  RenderSettings sheet_settings =
      sheet_from_frames ? frameSettings(output.frames) : movieSettings(output.movie);
  if (sheet) {
    // Every panel in the run's one auto window, as the frames have.
    sheet_settings.camera = runCamera(sheet_settings.camera, run_dir,
                                      sheet_from_frames ? "frames" : "movie", readState(states[0]));
  }
  if (sheet) Renderer check(sheet_settings);  // makes no GL context until it draws
  std::unique_ptr<SnapshotSink> sink;
  if (media) {
    if (output.frames.present) removeOldOutputs(out_dir / "frames", "frame_", ".png");
    // States are taken at the step nearest each multiple of output.interval (a little
    // before it as often as after), so each frame takes the stored state nearest its time.
    sink = makeMediaSink(output, out_dir, {}, 0.5 * output.interval, run_dir);
  }
  const std::filesystem::path vtk_dir = out_dir / "vtk";
  std::vector<PvdEntry> pvd;
  if (vtk) {
    removeOldOutputs(vtk_dir, "bodies_", ".vtp");
    std::filesystem::create_directories(vtk_dir);
  }

  std::signal(SIGINT, onRenderSignal);
  std::signal(SIGTERM, onRenderSignal);
  RenderProgress progress(states.size(), quiet);
  for (std::size_t k = 0; k < states.size(); ++k) {
    if (g_render_interrupted.load(std::memory_order_relaxed)) {
      if (sink) sink->finish();
      std::fprintf(stderr, "crater: interrupted; outputs so far are in %s\n",
                   out_dir.string().c_str());
      return 130;
    }
    const Snapshot snapshot = readState(states[k]);
    if (sink) sink->record(snapshot);
    if (vtk) {
      char name[32];
      std::snprintf(name, sizeof name, "bodies_%05zu.vtp", k);
      writeVtp(vtk_dir / name, snapshot);
      pvd.push_back({snapshot.time, name});
    }
    if (sheet) sheet->offer(snapshot);
    progress.update(k + 1, snapshot.time);
  }
  if (sink) sink->finish();

  if (media && !quiet) {
    std::printf("crater: %zu stored states -> %s:", states.size(), out_dir.string().c_str());
    if (output.frames.present) {
      std::printf(" %zu frames in frames/", countFiles(out_dir / "frames", ".png"));
    }
    if (output.movie.present) std::printf("%s movie.mp4", output.frames.present ? "," : "");
    std::printf("\n");
  }
  if (vtk) {
    writePvd(vtk_dir / "bodies.pvd", pvd);
    if (!quiet) {
      std::printf("crater: %zu stored states -> %s (ParaView, OVITO)\n", pvd.size(),
                  (vtk_dir / "bodies.pvd").string().c_str());
    }
  }
  if (sheet) {
    std::filesystem::create_directories(out_dir);
    const SheetPanels panels = sheetPanels(*sheet, scene, line);
    writePng(out_dir / "sheet.png", renderSheet(panels.snapshots, sheet_settings, panels.options));
    if (!quiet) {
      std::printf("crater: sheet of %zu panels -> %s (t =", panels.snapshots.size(),
                  (out_dir / "sheet.png").string().c_str());
      for (const Snapshot& s : panels.snapshots) std::printf(" %.4g ms", s.time * 1.0e3);
      std::printf(")\n");
    }
  }
  return 0;
#endif
}

}  // namespace crater
