// crater study convergence|stability SCENE.yaml [--out DIR] [--set KEY=VALUE]... [options]
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/errors.hpp"
#include "scene/scene_reader.hpp"
#include "study/convergence_study.hpp"
#include "study/stability_map.hpp"

namespace crater {
namespace {

constexpr const char* kStudyHelp = R"(crater study convergence|stability SCENE.yaml [--out DIR] [--set KEY=VALUE]... [options]

convergence: the scene at a ladder of time steps dt = t_c/10 ... t_c/400 for every
  integrator (velocity_verlet, symplectic_euler): (a) single collisions of the scene's
  grain and contact law against closed forms (restitution, overlap time, rebound angle
  and spin of an oblique impact), onset correction on and off; (b) where the scene has a
  bed and a projectile, max and final depth against the smallest-dt run on the same
  prepared bed, and the seed-to-seed spread of several beds. Writes collisions.csv,
  collision_orders.csv, bed_ladder.csv, bed_orders.csv, bed_seeds.csv, summary.txt and
  convergence_*.png (default DIR: runs/study-convergence-<scene name>).
  options: --ladder F1,F2,...  dt / t_c values, largest first
           --phases N          onset phases per closed-form point (default 8)
           --seeds N           beds for the spread (default 5)  --no-bed  skip part (b)
stability: the scene's projectile dropped on a small pile of its grains, over k_n, impact
  speed and dt / t_c: stable, overlap (> 0.1 of a radius), inaccurate (energy balance off
  by > 1 %) or blow-up (exit-3 kind). Writes stability.csv, stability_limits.csv,
  summary.txt and stability_map.png (default DIR: runs/study-stability-<scene name>).
  options: --kn K1,K2,...  --speeds V1,V2,...  --fractions F1,F2,...  --max-steps N
Plots need python3 with matplotlib (Debian python3-matplotlib); without it the tables are
still written and the summary says the plots were skipped.

exit codes: 0 done, 2 bad input
)";

std::vector<double> numbers(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !(v > 0)) throw std::invalid_argument(item);
      out.push_back(v);
    } catch (const std::exception&) {
      throw InputError(option + ": expected positive numbers separated by commas, got '" + text + "'");
    }
  }
  if (out.empty()) throw InputError(option + ": give at least one value");
  return out;
}

long long integer(const std::string& option, const std::string& text, long long min) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(text, &used);
    if (used == text.size() && v >= min) return v;
  } catch (const std::exception&) {
  }
  throw InputError(option + ": expected an integer >= " + std::to_string(min) + ", got '" + text + "'");
}

}  // namespace

int studyCommand(int argc, char** argv) {
  const CommandLine line = parseCommandLine(
      argc, argv, 2, {"--out", "--ladder", "--phases", "--seeds", "--kn", "--speeds", "--fractions", "--max-steps"},
      {"--quiet", "--no-bed", "--help"});
  if (line.has("--help")) {
    std::fputs(kStudyHelp, stdout);
    return 0;
  }
  if (line.positional.size() != 2 ||
      (line.positional[0] != "convergence" && line.positional[0] != "stability")) {
    throw InputError("crater study takes convergence or stability and one scene file (see crater study --help)");
  }
  const std::string kind = line.positional[0];
  const SceneDef scene = readScene(line.positional[1], line.sets);
  const std::string out = line.value("--out").value_or("runs/study-" + kind + "-" + scene.name);
  std::string summary;
  if (kind == "convergence") {
    ConvergenceOptions o;
    if (auto v = line.value("--ladder")) o.ladder = numbers("--ladder", *v);
    if (auto v = line.value("--phases")) o.phases = static_cast<int>(integer("--phases", *v, 1));
    if (auto v = line.value("--seeds")) o.band_seeds = static_cast<int>(integer("--seeds", *v, 0));
    o.bed = !line.has("--no-bed");
    o.band_dt_fraction = scene.time.dt_fraction;
    o.quiet = line.has("--quiet");
    summary = runConvergenceStudy(scene, o, out);
  } else {
    StabilityOptions o = defaultStabilityOptions();
    if (auto v = line.value("--kn")) o.kn = numbers("--kn", *v);
    if (auto v = line.value("--speeds")) o.speeds = numbers("--speeds", *v);
    if (auto v = line.value("--fractions")) o.dt_fractions = numbers("--fractions", *v);
    if (auto v = line.value("--max-steps")) o.max_steps = integer("--max-steps", *v, 1);
    o.quiet = line.has("--quiet");
    summary = runStabilityStudy(scene, o, out);
  }
  std::fputs(summary.c_str(), stdout);
  std::printf("crater: study %s -> %s\n", kind.c_str(), out.c_str());
  return 0;
}

}  // namespace crater
