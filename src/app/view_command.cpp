// crater view RUN_DIR | SCENE.yaml [--port P] [--host H] [--out DIR] [--set KEY=VALUE]...
// [--paused] [--quiet]: the interactive viewer, a local web page drawn by the off-screen
// renderer (src/view/). RUN_DIR: a finished or running run's stored states. SCENE.yaml: the
// scene simulated live into a run folder, paused and stepped from the page.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/errors.hpp"
#include "scene/scene_reader.hpp"
#ifdef CRATER_HAVE_VIEW
#include "view/frame_request.hpp"
#include "view/frame_service.hpp"
#include "view/live_session.hpp"
#include "view/query_params.hpp"
#include "view/run_reader.hpp"
#include "view/view_api.hpp"
#include "view/view_server.hpp"
#endif

namespace crater {
namespace {

constexpr const char* kViewHelp =
    R"(crater view RUN_DIR | SCENE.yaml [--port P] [--host H] [--out DIR] [--set KEY=VALUE]...
            [--paused] [--quiet]

Serves an interactive page for a run at http://H:P/ (default http://127.0.0.1:8080/),
drawn by crater's own off-screen renderer: time slider, play, step, pan (drag), zoom
(wheel), colour mode and range, force chains, click a disk for its id, radius, position,
velocity, omega, contacts and force; the projectile's path and its depth, velocity and
omega against time; PNG and MP4 export of the view.
  RUN_DIR      a run folder (crater run); a run still going adds its states as they come
  SCENE.yaml   runs the scene live into --out DIR (default runs/<scene name>) and serves
               it; the page pauses, resumes and steps the simulation (--set applies to
               the scene; --paused starts it paused)
  --port P     TCP port (default 8080; 0 picks a free one, printed)
  --host H     address to listen on (default 127.0.0.1, this machine only; from another
               machine use an SSH tunnel: ssh -L 8080:127.0.0.1:8080 HOST)
Stops on Ctrl-C (a live run then ends as an interrupted run, outputs kept).

exit codes: 0 stopped, 2 bad input (no run folder, bad scene, port in use)
)";

#ifdef CRATER_HAVE_VIEW
std::atomic<bool> g_view_stop{false};
extern "C" void onViewSignal(int) { g_view_stop.store(true); }
#endif

}  // namespace

int viewCommand(int argc, char** argv) {
  const CommandLine line = parseCommandLine(argc, argv, 2, {"--port", "--host", "--out"},
                                            {"--paused", "--quiet", "--help"});
  if (line.has("--help")) {
    std::fputs(kViewHelp, stdout);
    return 0;
  }
#ifndef CRATER_HAVE_VIEW
  throw InputError("crater view: this crater was built without the viewer (it needs the "
                   "renderer and cpp-httplib, libcpp-httplib-dev)");
#else
  if (line.positional.size() != 1) {
    throw InputError("crater view takes one run folder or scene file (see crater view --help)");
  }
  const std::string port_text = line.value("--port").value_or("8080");
  const auto port = parseInteger(port_text);
  if (!port || *port < 0 || *port > 65535) {
    throw InputError("--port: expected a TCP port 0..65535, got '" + port_text + "'");
  }
  const std::string host = line.value("--host").value_or("127.0.0.1");
  const std::filesystem::path target = line.positional[0];
  std::error_code error;
  const bool live = std::filesystem::is_regular_file(target, error);
  if (!live && !std::filesystem::is_directory(target, error)) {
    throw InputError(target.string() + ": no such run folder or scene file");
  }

  std::unique_ptr<LiveSession> session;
  std::filesystem::path run_dir = target;
  if (live) {
    const SceneDef scene = readScene(target.string(), line.sets);
    run_dir = line.value("--out").value_or("runs/" + scene.name);
    std::filesystem::create_directories(run_dir);
    session = std::make_unique<LiveSession>(scene, run_dir, line.has("--paused"));
  } else {
    if (!line.sets.empty() || line.value("--out") || line.has("--paused")) {
      throw InputError("--set, --out and --paused are for a live scene (crater view SCENE.yaml); "
                       "a run folder is shown as it was run");
    }
    if (!std::filesystem::is_regular_file(target / "scene.yaml", error)) {
      throw InputError(target.string() + ": not a run folder (it has no scene.yaml)");
    }
  }
  RunReader run(run_dir);
  FrameService frames(run);
  ViewApi api(run, frames, session.get());
  ViewServer server(api);
  const int bound = server.bind(host, static_cast<int>(*port));
  if (!line.has("--quiet")) {
    std::printf("crater view: %s %s at http://%s:%d/ (Ctrl-C stops)\n",
                live ? "live run of" : "run", run_dir.string().c_str(), host.c_str(), bound);
    std::fflush(stdout);
  }
  std::signal(SIGINT, onViewSignal);
  std::signal(SIGTERM, onViewSignal);
  std::thread watcher([&] {
    while (!g_view_stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    server.stop();
  });
  server.serve();
  g_view_stop.store(true);
  watcher.join();
  if (session) session->stop();
  return 0;
#endif
}

}  // namespace crater
