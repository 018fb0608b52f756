// crater study: both subcommands end to end on tiny grids, so the tables and the summary
// they promise exist and say what the docs say they say.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace crater {
namespace {

using test::csvRows;

const std::string kSource = CRATER_SOURCE_DIR;

int countLinesWith(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) n += line.find(what) != std::string::npos;
  return n;
}

std::size_t columnOf(const std::vector<std::string>& header, const std::string& name) {
  const auto at = std::find(header.begin(), header.end(), name);
  EXPECT_NE(at, header.end()) << "no column " << name;
  return static_cast<std::size_t>(at - header.begin());
}

// The order the scheme has for a measure (docs/accuracy.md): velocity Verlet with the onset
// correction is second order in everything; without it the dashpot's first sample makes
// the impulses (restitution, rebound angle, spin) first order, while the overlap time, set by
// the positions, stays second order; symplectic Euler's dashpot reads a velocity half a step
// off, so it is first order in everything.
double schemeOrder(const std::string& integrator, const std::string& onset, const std::string& measure) {
  if (integrator == "symplectic_euler") return 1.0;
  return onset == "on" || measure == "overlap_time" ? 2.0 : 1.0;
}

TEST(StudyCommand, ConvergenceWritesTablesAndOrders) {
  const auto dir = test::freshDirectory("study-convergence");
  const auto r = test::runCrater("study convergence " + kSource +
                                     "/scenes/two_disks.yaml --ladder 0.04,0.02,0.01 --phases 2 "
                                     "--out out --quiet", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string table = test::readFile(dir / "out/collisions.csv");
  // 2 integrators x onset on/off x 3 steps, and a header.
  EXPECT_EQ(countLinesWith(table, "_"), 1 + 12) << table;
  const auto errors = csvRows(table);
  const auto orders = csvRows(test::readFile(dir / "out/collision_orders.csv"));
  ASSERT_EQ(orders.size(), 1u + 16u);  // 2 integrators x onset on/off x 4 measures
  const auto& head = orders[0];
  const std::size_t c_int = columnOf(head, "integrator"), c_onset = columnOf(head, "onset_correction"),
                    c_measure = columnOf(head, "measure"), c_order = columnOf(head, "observed_order"),
                    c_finest = columnOf(head, "order_finest_pair");
  const std::size_t c_dt = columnOf(errors[0], "dt");
  for (std::size_t k = 1; k < orders.size(); ++k) {
    const auto& row = orders[k];
    ASSERT_EQ(row.size(), head.size());
    SCOPED_TRACE(row[c_int] + " onset " + row[c_onset] + " " + row[c_measure]);
    const double observed = std::stod(row[c_order]), finest = std::stod(row[c_finest]);
    // What the numerics imply; the docs' table over the whole ladder is within 0.15 of it,
    // this coarse ladder (t_c/25 to t_c/100, 2 phases) within 0.2.
    EXPECT_NEAR(observed, schemeOrder(row[c_int], row[c_onset], row[c_measure]), 0.2);
    // The orders are the slopes of ln(rms error) against ln(dt) in collisions.csv: the
    // least-squares slope over the ladder, and the slope of its two finest steps.
    const std::size_t c_err = columnOf(errors[0], row[c_measure] + "_rms");
    std::vector<double> ln_dt, ln_err;
    for (std::size_t e = 1; e < errors.size(); ++e) {
      if (errors[e][0] != row[c_int] || errors[e][1] != row[c_onset]) continue;
      ln_dt.push_back(std::log(std::stod(errors[e][c_dt])));
      ln_err.push_back(std::log(std::stod(errors[e][c_err])));
    }
    ASSERT_EQ(ln_dt.size(), 3u);
    const double n = 3.0;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      sx += ln_dt[i];
      sy += ln_err[i];
      sxx += ln_dt[i] * ln_dt[i];
      sxy += ln_dt[i] * ln_err[i];
    }
    EXPECT_NEAR(observed, (n * sxy - sx * sy) / (n * sxx - sx * sx), 1e-6);
    EXPECT_NEAR(finest, (ln_err[1] - ln_err[2]) / (ln_dt[1] - ln_dt[2]), 1e-6);
  }
  EXPECT_NE(r.output.find("order"), std::string::npos) << r.output;
  // The plots need python3 with matplotlib (scripts/setup.sh installs it): without it the
  // study says so, and the test is reported skipped after the tables' checks.
  const bool plotted = r.output.find("plots written") != std::string::npos;
  if (!plotted) {
    EXPECT_NE(r.output.find("plots skipped"), std::string::npos) << r.output;
  }
  CRATER_NEEDS(plotted, "the convergence plots were not drawn; the study said:\n" + r.output);
}

TEST(StudyCommand, StabilityMapsStableAndUnstableSteps) {
  const auto dir = test::freshDirectory("study-stability");
  const auto r = test::runCrater("study stability " + kSource +
                                     "/scenes/two_disks.yaml --kn 1e6 --speeds 1,300 "
                                     "--fractions 0.02,0.6 --max-steps 20000 --out out --quiet", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string table = test::readFile(dir / "out/stability.csv");
  EXPECT_EQ(countLinesWith(table, ",0.02,stable,"), 1) << table;   // 1 m/s at t_c/50
  EXPECT_EQ(countLinesWith(table, ",blow-up,"), 3) << table;       // 300 m/s, and dt = 0.6 t_c
  EXPECT_NE(r.output.find("core refusal limit"), std::string::npos) << r.output;
}

TEST(StudyCommand, BadOptionsAreRefused) {
  const auto dir = test::freshDirectory("study-bad");
  auto r = test::runCrater("study convergence " + kSource + "/scenes/two_disks.yaml --ladder 0.1,x", dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--ladder"), std::string::npos) << r.output;
  r = test::runCrater("study sideways " + kSource + "/scenes/two_disks.yaml", dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
}  // namespace crater
