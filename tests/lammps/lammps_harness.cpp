#include "lammps/lammps_harness.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "support/test_support.hpp"

namespace crater::test {

bool haveLammps() { return std::system("command -v lmp >/dev/null 2>&1") == 0; }

std::string lammpsLawVars(const LammpsLaw& law) {
  char text[320];
  std::snprintf(text, sizeof text, " -var kn %.17g -var kt %.17g -var gn %.17g -var gt %.17g -var mu %.17g",
                law.kn, law.kt, law.gamma_n, law.gamma_t, law.mu);
  return text;
}

bool runCraterAndExportStart(const std::filesystem::path& dir, const std::string& scene,
                             const std::string& run, const std::string& data) {
  const ProgramResult ran = runCrater("run " + scene + " --quiet --out " + run, dir);
  if (ran.exit_code != 0) {
    ADD_FAILURE() << "crater run " << scene << " exited " << ran.exit_code << ":\n" << ran.output;
    return false;
  }
  const ProgramResult exported =
      runCrater("export " + run + " --state start --format lammps-data --out " + data, dir);
  if (exported.exit_code != 0) {
    ADD_FAILURE() << "crater export " << run << " exited " << exported.exit_code << ":\n"
                  << exported.output;
    return false;
  }
  return true;
}

bool runLammps(const std::filesystem::path& dir, const std::filesystem::path& deck,
               const std::string& vars) {
  const std::string command = "cd '" + dir.string() + "' && lmp -in '" + deck.string() + "'" + vars +
                              " -log none > lmp.out 2>&1";
  if (std::system(command.c_str()) != 0) {
    ADD_FAILURE() << "lmp -in " << deck << vars << " failed:\n" << readFile(dir / "lmp.out");
    return false;
  }
  return true;
}

std::vector<PackedBody> dumpFrameAt(const std::filesystem::path& dump, long step) {
  const std::string text = readFile(dump);
  const std::string head = "ITEM: TIMESTEP\n" + std::to_string(step) + "\n";
  const std::size_t begin = text.find(head);
  if (begin == std::string::npos) {
    ADD_FAILURE() << dump << " has no frame at step " << step;
    return {};
  }
  const std::size_t end = text.find("ITEM: TIMESTEP", begin + head.size());
  const std::string frame = text.substr(begin, end == std::string::npos ? end : end - begin);
  return parsePacking(frame, PackingFormat::kLammpsDump,
                      dump.filename().string() + " (step " + std::to_string(step) + ")");
}

std::vector<PackedBody> storedStateAt(const std::filesystem::path& dir, const std::string& run,
                                      double time) {
  char args[512];
  std::snprintf(args, sizeof args, "export %s --state %.17g --format csv --out state.csv", run.c_str(), time);
  const ProgramResult exported = runCrater(args, dir);
  if (exported.exit_code != 0) {
    ADD_FAILURE() << "crater " << args << " exited " << exported.exit_code << ":\n" << exported.output;
    return {};
  }
  return readPacking(dir / "state.csv", PackingFormat::kCsv);
}

double Difference::largest() const { return std::max({position, velocity, spin}); }

Difference compareBodies(const std::vector<PackedBody>& crater,
                         const std::vector<PackedBody>& lammps, double length, double speed) {
  std::map<std::int64_t, const PackedBody*> other;
  for (const PackedBody& b : lammps) other[b.id] = &b;
  EXPECT_EQ(crater.size(), lammps.size()) << "the two codes hold different numbers of bodies";
  Difference d;
  for (const PackedBody& a : crater) {
    const auto found = other.find(a.id);
    if (found == other.end()) {
      ADD_FAILURE() << "body " << a.id << " is missing from LAMMPS's output";
      continue;
    }
    const PackedBody& b = *found->second;
    d.position = std::max({d.position, std::abs(a.x - b.x) / length, std::abs(a.y - b.y) / length});
    d.velocity = std::max({d.velocity, std::abs(a.vx - b.vx) / speed, std::abs(a.vy - b.vy) / speed});
    d.spin = std::max(d.spin, std::abs(a.omega - b.omega) * length / speed);
  }
  return d;
}

}  // namespace crater::test
