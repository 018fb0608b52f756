// crater: the command-line program. Dispatches to one subcommand and maps the errors to
// the exit codes of INTERFACES.md: 2 bad input, 3 numerical failure, 130 interrupted.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "app/commands.hpp"
#include "core/errors.hpp"

#ifndef CRATER_VERSION
#define CRATER_VERSION "0.0.0"
#endif

namespace {

constexpr const char* kUsage = R"(crater: 2D soft-disk DEM of projectiles hitting granular beds

usage:
  crater run SCENE.yaml [--out DIR] [--set KEY=VALUE]... [--quiet]
      simulate a scene into a run folder (default runs/<scene name>)
  crater run --resume RUN_DIR [--quiet]
      continue a stopped run from its checkpoint, bit-identical to a run never stopped
  crater check SCENE.yaml [--set KEY=VALUE]...
      validate a scene and print its derived quantities (masses, contact time, step)
  crater render RUN_DIR [--out DIR] [--set KEY=VALUE]... [--sheet T1,T2,...] [--vtk]
      frames and movie again from a run's stored states, with other settings (default
      DIR: RUN_DIR/render); --sheet: one figure of the states nearest those times [s];
      --vtk: a ParaView/OVITO series (.vtp per state, .pvd)
  crater study convergence|stability SCENE.yaml [--out DIR] [--set KEY=VALUE]...
      error against run time over a dt ladder; stability map over k_n, speed, dt/t_c
  crater bench [SCENE.yaml] [--sizes N,...] [--threads T,...] [--steps S] [--set KEY=VALUE]...
      throughput (particle-steps/s) of the reference problem at several sizes and threads
  crater view RUN_DIR | SCENE.yaml [--port P] [--host H]
      interactive inspection: a local web page (default http://127.0.0.1:8080/);
      SCENE.yaml runs the scene live, paused and stepped from the page
  crater sweep SWEEP.yaml [--jobs N] [--out DIR] [--quiet]
      the product of a sweep file's values over a base scene, N runs at a time (or
      mpirun -np N crater sweep ...); sweep.csv of every run's summary, plots/
  crater export RUN_DIR [--state T|start|final] --format csv|lammps-data|lammps-dump
                [--out FILE] [--grains]
      a stored state as a packing file for LAMMPS, OVITO or another scene's bed.file
  crater --help | --version

  --set KEY=VALUE overrides one scene value; KEY is a dotted path (bed.seed=3,
  projectile.velocity=[0,-35]); VALUE is read as YAML, and null removes the key
  (output.frames=null: no frames). Every subcommand has --help.

exit codes: 0 done, 2 bad input, 3 numerical failure, 130 interrupted
)";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  if (command == "--version") {
    std::printf("crater %s\n", CRATER_VERSION);
    return 0;
  }
  try {
    if (command == "run") return crater::runCommand(argc, argv);
    if (command == "check") return crater::checkCommand(argc, argv);
    if (command == "render") return crater::renderCommand(argc, argv);
    if (command == "bench") return crater::benchCommand(argc, argv);
    if (command == "study") return crater::studyCommand(argc, argv);
    if (command == "view") return crater::viewCommand(argc, argv);
    if (command == "sweep") return crater::sweepCommand(argc, argv);
    if (command == "export") return crater::exportCommand(argc, argv);
    std::fprintf(stderr, "crater: unknown command '%s'\n\n%s", command.c_str(), kUsage);
    return 2;
  } catch (const crater::InputError& e) {
    std::fprintf(stderr, "crater: error: %s\n", e.what());
    return 2;
  } catch (const crater::Interrupted& e) {
    std::fprintf(stderr, "crater: %s\n", e.what());
    return 130;
  } catch (const crater::NumericalFailure& e) {
    std::fprintf(stderr, "crater: numerical failure: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crater: error: %s\n", e.what());
    return 1;
  }
}
