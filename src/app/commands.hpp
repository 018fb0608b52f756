// The subcommands of the crater program, one file each. Each returns the exit code
// (INTERFACES.md); errors are exceptions caught once in main.
#pragma once

namespace crater {

int runCommand(int argc, char** argv);
int checkCommand(int argc, char** argv);
/// crater render RUN_DIR: frames, movie, figure sheet or VTK again from stored states
/// (says the build has no renderer, exit 2, when built without CRATER_HAVE_RENDER).
int renderCommand(int argc, char** argv);
/// crater bench: throughput of the reference problem at several sizes and thread counts.
int benchCommand(int argc, char** argv);
/// crater study convergence|stability SCENE.yaml: error against run time, stability map.
int studyCommand(int argc, char** argv);
/// crater view RUN_DIR | SCENE.yaml: the interactive viewer (a local web page).
int viewCommand(int argc, char** argv);
/// crater sweep SWEEP.yaml: many runs (threads, or MPI ranks under mpirun), table, plots.
int sweepCommand(int argc, char** argv);
/// crater export RUN_DIR --format F: a stored state as a packing file (CSV, LAMMPS data, dump).
int exportCommand(int argc, char** argv);

}  // namespace crater
