// The LAMMPS cross-check's two halves: a scene run by the crater program and its start,
// exported by `crater export --state start --format lammps-data`, run by Debian's LAMMPS
// (`lmp`) with a deck of tests/lammps/; both ends read back through Crater's
// packing readers (final_state.csv and stored states as csv, LAMMPS's dump as lammps-dump)
// and compared body by body.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/packing_file.hpp"

namespace crater::test {

/// Whether `lmp` is on the PATH.
bool haveLammps();

/// The contact law as LAMMPS's gran/hooke/history and wall/gran hooke/history take it.
struct LammpsLaw {
  double kn = 2.5e6;                ///< N/m
  double kt = 2.5e6 * 2.0 / 7.0;    ///< N/m
  double gamma_n = 0.0;             ///< 1/s, per unit effective mass
  double gamma_t = 0.0;             ///< 1/s, per unit effective mass
  double mu = 0.0;                  ///< Coulomb coefficient
};

/// `-var NAME VALUE` for every law parameter, with 17 digits.
std::string lammpsLawVars(const LammpsLaw& law);

/// Runs `crater run SCENE --out RUN` in `dir` and writes RUN's start as DATA (lammps-data);
/// fails the test (ADD_FAILURE) and returns false where either step fails.
bool runCraterAndExportStart(const std::filesystem::path& dir, const std::string& scene,
                             const std::string& run, const std::string& data);

/// Runs `lmp -in DECK VARS` in `dir`; fails the test and returns false where it fails.
bool runLammps(const std::filesystem::path& dir, const std::filesystem::path& deck,
               const std::string& vars);

/// The frame of a LAMMPS dump file at TIMESTEP `step` (the file may hold many frames).
std::vector<PackedBody> dumpFrameAt(const std::filesystem::path& dump, long step);

/// The bodies of a run's stored state nearest `time` [s], through `crater export --state`
/// (positions as stored, in double precision; velocities as single-precision floats).
std::vector<PackedBody> storedStateAt(const std::filesystem::path& dir, const std::string& run,
                                      double time);

/// The largest differences between two sets of the same bodies (matched by id), each over
/// its scale: lengths over `length` [m], speeds over `speed` [m/s], spins over
/// speed / length [rad/s]. Fails the test where a body is missing from either.
struct Difference {
  double position = 0.0, velocity = 0.0, spin = 0.0;
  double largest() const;
};
Difference compareBodies(const std::vector<PackedBody>& crater,
                         const std::vector<PackedBody>& lammps, double length, double speed);

}  // namespace crater::test
