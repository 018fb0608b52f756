// Shared set-ups for the tests: small worlds built by hand, and running the crater binary.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/world.hpp"

namespace crater::test {

/// A contact law with the given restitution and friction (k_n = 2.5e6 N/m,
/// k_t = 2/7 k_n unless given), dashpot from the clipped model.
ContactLaw makeLaw(double restitution, double friction, FrictionCap cap = FrictionCap::kElastic,
                   double kn = 2.5e6, double kt_ratio = 2.0 / 7.0);

/// A world with no gravity and no walls unless given, using `law` for bodies and walls.
WorldConfig makeConfig(const ContactLaw& law, double dt_fraction = 0.02, bool gravity = false);

/// Walls of a box [0, width] x [0, height].
Walls boxWalls(double width, double height, bool left, bool right, bool bottom, bool top);

/// Runs steps until `done(world)` or max_steps; returns the steps taken.
template <class Done>
std::int64_t runUntil(World& world, std::int64_t max_steps, Done done) {
  std::int64_t k = 0;
  while (k < max_steps && !done(world)) {
    world.step();
    ++k;
  }
  return k;
}

/// Whether the environment says CI=true, as CI services set it.
bool underCi();

/// Whether this test program was built with OpenMP (tests/CMakeLists.txt builds the tests
/// with it exactly where crater_core has it). Without it, N threads run the serial code.
#ifdef _OPENMP
inline constexpr bool kHaveOpenMp = true;
#else
inline constexpr bool kHaveOpenMp = false;
#endif

/// Ends the running test where something it needs is missing: skipped, saying why (ctest
/// reports it as skipped), or, under CI=true, failed, since scripts/setup.sh installs
/// everything the suite needs and a CI machine must have it. For a test's body.
#define CRATER_NEEDS(available, what)                                                          \
  do {                                                                                         \
    if (!(available)) {                                                                        \
      if (::crater::test::underCi()) {                                                         \
        FAIL() << what << " (CI=true: scripts/setup.sh installs it, so this test must run)";   \
      }                                                                                        \
      GTEST_SKIP() << what;                                                                    \
    }                                                                                          \
  } while (0)

/// A threaded comparison needs OpenMP: without it, it would compare serial with serial.
#define CRATER_NEEDS_OPENMP()                                                                  \
  CRATER_NEEDS(::crater::test::kHaveOpenMp,                                                    \
               "built without OpenMP (gcc's libgomp): N threads would run the serial code, "   \
               "so the comparison would be serial against serial")

/// Result of running the crater program.
struct ProgramResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs `crater ARGS` (from CRATER_BINARY) in the working directory `cwd`.
ProgramResult runCrater(const std::string& args, const std::filesystem::path& cwd = ".");

/// `crater ARGS` started in the background (stdout and stderr to `log`): its pid, so a
/// test can signal it mid-run.
int startCrater(const std::string& args, const std::filesystem::path& cwd,
                const std::filesystem::path& log);
/// Waits for a started crater; its exit code, or 128 + the signal that killed it.
int waitCrater(int pid);

/// A fresh, empty directory under the system's temporary directory, private to this process.
std::filesystem::path freshDirectory(const std::string& name);

/// The rows of a CSV text, each split at its commas (the program's tables quote nothing).
std::vector<std::vector<std::string>> csvRows(const std::string& text);

/// Writes text to a file, creating parents.
void writeFile(const std::filesystem::path& path, const std::string& text);
std::string readFile(const std::filesystem::path& path);

/// A packed polydisperse bed: rows x cols grains on a square grid of `spacing` [m] from
/// (1 mm, 1 mm), radii 0.45-0.55 mm (overlapping where the spacing is 1 mm), velocity
/// components within +-speed/2 [m/s] and spins within +-spin/2 [rad/s], drawn per grain in
/// the order vx, vy, omega, radius from a fixed 64-bit LCG seeded with `seed`.
struct JitteredGrid {
  int rows = 0, cols = 0;
  std::uint64_t seed = 1;
  double spacing = 1.0e-3, speed = 2.0, spin = 2000.0;
};
void addJitteredGrid(World& world, const JitteredGrid& grid);

}  // namespace crater::test
