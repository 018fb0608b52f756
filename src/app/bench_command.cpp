// crater bench [SCENE.yaml] [--sizes N,...] [--threads T,...] [--steps S] [--interleave L] [--pin]
// [--set KEY=VALUE]...:
// throughput of the performance reference problem at several sizes and thread counts.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/errors.hpp"
#include "bench/thread_pinning.hpp"
#include "bench/bench_problem.hpp"
#include "scene/scene_reader.hpp"

#ifndef CRATER_SOURCE_DIR
#define CRATER_SOURCE_DIR "."
#endif

namespace crater {
namespace {

constexpr const char* kBenchHelp = R"(crater bench [SCENE.yaml] [--sizes N,...] [--threads T,...] [--steps S] [--interleave L] [--pin] [--set KEY=VALUE]...
crater bench [SCENE.yaml] --features [--rounds R] [--steps S] [--pin]   (R default 1)

Throughput of the performance reference problem (default scenes/bench/reference.yaml:
16,000 mono-sized 1.5 mm disks, a 12 mm steel disk at 35 m/s, dt = 7.4e-8 s). Its bed is
prepared once (cached), then cut to a narrower box or laid side by side to reach each size
(same packing and depth), and stepped S times (default 2000, after 200 untimed steps) for
each thread count. Prints particle-steps/s, ns per particle-step, contacts and neighbour
pairs per particle and the memory per particle and per pair (what the world keeps, and the
resident memory the case added: 0 where it reused what an earlier case freed) and the share
of the machine's CPU time its hypervisor took while the case ran (steal, from /proc/stat: a
figure above a percent or so means the host was busy); then, per thread count, how
far the cost per particle-step spreads over the sizes (+-(max - min) / (max + min)), and per
size the speed-up of each thread count over the first: from the best rounds and, with R >= 2,
round by round (a round runs a size's thread counts back to back), their median first.

  --sizes    grain counts (default 4000,16000,64000,256000)
  --threads  thread counts (default 1,2)
  --rounds   run every case R times, round after round, and print the best (default 1)
  --interleave  step a size's thread counts side by side, L steps each in turn (the order
             reversed every other turn), not one after the other: on a machine whose speed
             drifts over seconds, the speed-ups are then measured through the same drift;
             it also prints them from the slices in which the hypervisor stole no tick
  --pin      bind thread t of every case to the t-th CPU the process may use (Linux): the
             one-thread case then runs on the CPU of the two-thread case's first thread, so
             on a machine whose CPUs run at different speeds the speed-up compares like with
             like; without it the system places the threads, and moves them

--features measures what a scene saves by not using a feature: the same prepared bed
stepped on one thread as it is and without friction (contact.friction = walls.friction = 0:
no tangential history is kept and no torques are formed), with one material (every body
glass, contact's own values: the law without a table, as given) and with two (a steel
projectile with its own restitution, friction and glass-steel entry: every pair through
the material table), the cases interleaved over R rounds and the best round of each
reported, with the ratio to the first.
)";

/// The scene without friction on grains and walls: what a frictionless scene runs.
SceneDef frictionless(SceneDef scene) {
  scene.contact.friction = 0.0;
  scene.walls.friction = 0.0;
  return scene;
}

/// The scene with materials: the bed and projectiles glass (contact's values), or with
/// `steel` the projectiles steel, whose pair with glass has an entry of its own.
SceneDef withMaterials(SceneDef scene, bool steel) {
  MaterialDef glass, metal;
  glass.name = "glass";
  scene.materials = {glass};
  if (steel) {
    metal.name = "steel";
    metal.restitution = 0.8;
    metal.friction = 0.3;
    scene.materials.push_back(metal);
    ContactPairDef pair;
    pair.pair = {"steel", "glass"};
    pair.restitution = 0.6;
    pair.friction = 0.4;
    scene.contacts = {pair};
  }
  scene.bed.material = "glass";
  for (ProjectileDef& p : scene.projectiles) p.material = steel ? "steel" : "glass";
  return scene;
}

/// `bed` with the bodies other than grains of material 1 (steel in withMaterials).
BenchBed withSteelOthers(BenchBed bed) {
  for (BodySpec& b : bed.others) b.material = 1;
  return bed;
}

int featuresBench(const SceneDef& scene, const std::filesystem::path& file, long long steps,
                  long long rounds) {
  const BenchBed bed = benchBedOf(scene);
  const BenchBed steel_bed = withSteelOthers(bed);
  struct Case {
    const char* name;
    SceneDef scene;
    const BenchBed* bodies;
    BenchFigures best;
  };
  std::vector<Case> cases = {{"as given", scene, &bed, {}},
                             {"frictionless", frictionless(scene), &bed, {}},
                             {"one material", withMaterials(scene, false), &bed, {}},
                             {"two materials", withMaterials(scene, true), &steel_bed, {}}};
  std::printf("crater bench --features: %s, %zu bodies, 1 thread, %lld timed steps per case, best of %lld rounds\n",
              file.c_str(), bed.grains.size() + bed.others.size(), steps, rounds);
  for (long long r = 0; r < rounds; ++r) {
    for (Case& c : cases) {
      const BenchFigures f = runBenchCase(c.scene, *c.bodies, 1, steps, 200);
      if (f.particle_steps_per_s > c.best.particle_steps_per_s) c.best = f;
    }
  }
  std::printf("%-14s %16s %12s %10s %12s %10s\n", "case", "particle-steps/s", "ns/p-step", "B/pair",
              "contacts/p", "speed-up");
  for (const Case& c : cases) {
    std::printf("%-14s %16.4g %12.2f %10.1f %12.2f %10.3f\n", c.name, c.best.particle_steps_per_s,
                1e9 / c.best.particle_steps_per_s, c.best.bytes_per_pair, c.best.contacts_per_particle,
                c.best.particle_steps_per_s / cases.front().best.particle_steps_per_s);
  }
  return 0;
}


std::vector<long long> numberList(const std::string& option, const std::string& text) {
  std::vector<long long> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    long long v = 0;
    try {
      v = std::stoll(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || v <= 0) {
      throw InputError(option + " " + text + ": expected positive integers separated by commas, got '" + item + "'");
    }
    out.push_back(v);
  }
  if (out.empty()) throw InputError(option + ": give at least one value");
  return out;
}

std::filesystem::path referenceScene() {
  const std::filesystem::path here = "scenes/bench/reference.yaml";
  if (std::filesystem::exists(here)) return here;
  return std::filesystem::path(CRATER_SOURCE_DIR) / here;
}

/// The scaling rows (the figures bench/RESULTS.md reports): per thread count, the spread of
/// the cost per particle-step over the sizes as +-(max - min) / (max + min), that is around
/// the middle of the range (goal +-25 %); per size, the speed-up of each
/// larger thread count over the smallest (goal at least 1.8 for 2 threads at 64k).
///
/// `rounds[r][c]` is case c's particle-steps/s in round r. A round measures a size's thread
/// counts back to back, so the ratio within a round cancels a shared machine's slow drift,
/// which the best rounds, taken case by case, do not: with two rounds or more each round's
/// speed-up is printed too, after their median.
void printScaling(const std::vector<BenchFigures>& best, const std::vector<std::vector<double>>& rounds,
                  std::size_t sizes, const std::vector<long long>& threads) {
  for (std::size_t t = 0; t < threads.size() && sizes > 1; ++t) {
    double lo = 0.0, hi = 0.0;
    for (std::size_t b = 0; b < sizes; ++b) {
      const double ns = 1e9 / best[b * threads.size() + t].particle_steps_per_s;
      lo = b == 0 ? ns : std::min(lo, ns);
      hi = b == 0 ? ns : std::max(hi, ns);
    }
    std::printf("cost per particle-step, %lld thread(s): %.2f to %.2f ns, +-%.1f %% of the middle (%.2f ns)\n",
                threads[t], lo, hi, 100.0 * (hi - lo) / (hi + lo), 0.5 * (lo + hi));
  }
  for (std::size_t t = 1; t < threads.size(); ++t) {
    std::printf("speed-up of %lld threads over %lld:", threads[t], threads[0]);
    for (std::size_t b = 0; b < sizes; ++b) {
      const BenchFigures& base = best[b * threads.size()];
      const BenchFigures& more = best[b * threads.size() + t];
      std::printf("%s %zu: %.2fx", b == 0 ? "" : ",", base.particles,
                  more.particle_steps_per_s / base.particle_steps_per_s);
    }
    std::printf("\n");
  }
  if (rounds.size() < 2) return;
  for (std::size_t t = 1; t < threads.size(); ++t) {
    std::printf("speed-up of %lld threads over %lld round by round (median, then each round):", threads[t], threads[0]);
    for (std::size_t b = 0; b < sizes; ++b) {
      std::vector<double> ratios;
      for (const std::vector<double>& round : rounds) {
        ratios.push_back(round[b * threads.size() + t] / round[b * threads.size()]);
      }
      std::vector<double> sorted = ratios;
      std::sort(sorted.begin(), sorted.end());
      const std::size_t m = sorted.size() / 2;
      const double median = sorted.size() % 2 == 1 ? sorted[m] : 0.5 * (sorted[m - 1] + sorted[m]);
      std::printf("%s %zu: %.2fx (", b == 0 ? "" : ",", best[b * threads.size()].particles, median);
      for (std::size_t r = 0; r < ratios.size(); ++r) std::printf("%s%.2f", r == 0 ? "" : ", ", ratios[r]);
      std::printf(")");
    }
    std::printf("\n");
  }
}

/// With --interleave: each size's speed-up from the slices in which the hypervisor took no
/// tick from any thread count, over all rounds (`clean` holds each case's sums), a figure a
/// busy host bends far less than the others.
void printCleanScaling(const std::vector<BenchFigures>& clean, std::size_t sizes, const std::vector<long long>& threads) {
  auto speed = [](const BenchFigures& f) {
    return f.clean_wall_s > 0 ? static_cast<double>(f.particles) * static_cast<double>(f.clean_steps) / f.clean_wall_s
                              : 0.0;
  };
  for (std::size_t t = 1; t < threads.size(); ++t) {
    std::printf("speed-up of %lld threads over %lld in the slices with no steal (clean slices of all):", threads[t],
                threads[0]);
    for (std::size_t b = 0; b < sizes; ++b) {
      const BenchFigures& base = clean[b * threads.size()];
      const BenchFigures& more = clean[b * threads.size() + t];
      std::printf("%s %zu: ", b == 0 ? "" : ",", base.particles);
      if (speed(base) > 0 && speed(more) > 0) {
        std::printf("%.2fx (%lld of %lld)", speed(more) / speed(base),
                    static_cast<long long>(more.clean_slices), static_cast<long long>(more.slices));
      } else {
        std::printf("none clean (0 of %lld)", static_cast<long long>(more.slices));
      }
    }
    std::printf("\n");
  }
}

/// What --pin bound, or that it could not.
void printPinning(const std::vector<int>& cpus) {
  if (cpus.empty()) {
    std::printf("threads not pinned: this system does not let threads be bound to CPUs\n");
    return;
  }
  std::printf("threads pinned:");
  for (std::size_t t = 0; t < cpus.size(); ++t) std::printf("%s thread %zu on CPU %d", t == 0 ? "" : ",", t, cpus[t]);
  std::printf("\n");
}

}  // namespace

int benchCommand(int argc, char** argv) {
  const CommandLine line =
      parseCommandLine(argc, argv, 2, {"--sizes", "--threads", "--steps", "--rounds", "--interleave"}, {"--help", "--features", "--pin"});
  if (line.has("--help")) {
    std::fputs(kBenchHelp, stdout);
    return 0;
  }
  if (line.positional.size() > 1) throw InputError("crater bench takes at most one scene (see crater bench --help)");
  const std::filesystem::path scene_file =
      line.positional.empty() ? referenceScene() : std::filesystem::path(line.positional[0]);
  const SceneDef scene = readScene(scene_file, line.sets);
  const auto sizes = numberList("--sizes", line.value("--sizes").value_or("4000,16000,64000,256000"));
  const auto threads = numberList("--threads", line.value("--threads").value_or("1,2"));
  const auto steps = numberList("--steps", line.value("--steps").value_or("2000")).front();

  const auto rounds = numberList("--rounds", line.value("--rounds").value_or("1")).front();
  const std::optional<std::string> interleave_text = line.value("--interleave");
  const long long slice = interleave_text ? numberList("--interleave", *interleave_text).front() : 0;
  if (line.has("--pin")) printPinning(pinTeamToCpus(static_cast<int>(*std::max_element(threads.begin(), threads.end()))));
  if (line.has("--features")) return featuresBench(scene, scene_file, steps, rounds);

  const BenchBed base = benchBedOf(scene);
  std::printf("crater bench: %s, %zu grains in the prepared bed, %lld timed steps per case, best of %lld round(s)",
              scene_file.c_str(), base.grains.size(), steps, rounds);
  if (slice > 0) std::printf(", thread counts interleaved %lld steps at a time", slice);
  std::printf("\n");
  std::vector<BenchBed> beds;
  for (long long size : sizes) beds.push_back(resizedBed(base, static_cast<std::size_t>(size)));
  // Every case once per round, the rounds one after the other: a slow spell of a shared
  // machine then costs one round of every case, not all rounds of one.
  std::vector<BenchFigures> best(beds.size() * threads.size());
  std::vector<BenchFigures> clean(best.size());  // the clean slices' sums (--interleave)
  std::vector<std::vector<double>> speeds(static_cast<std::size_t>(rounds), std::vector<double>(best.size()));
  for (long long r = 0; r < rounds; ++r) {
    for (std::size_t b = 0; b < beds.size(); ++b) {
      std::vector<BenchFigures> found;
      if (slice > 0) {
        const std::vector<int> counts(threads.begin(), threads.end());
        found = runInterleavedCases(scene, beds[b], counts, steps, 200, slice);
      } else {
        for (long long t : threads) found.push_back(runBenchCase(scene, beds[b], static_cast<int>(t), steps, 200));
      }
      for (std::size_t t = 0; t < threads.size(); ++t) {
        const BenchFigures& f = found[t];
        BenchFigures& keep = best[b * threads.size() + t];
        if (f.particle_steps_per_s > keep.particle_steps_per_s) keep = f;
        speeds[static_cast<std::size_t>(r)][b * threads.size() + t] = f.particle_steps_per_s;
        BenchFigures& sum = clean[b * threads.size() + t];
        sum.particles = f.particles;
        sum.slices += f.slices;
        sum.clean_slices += f.clean_slices;
        sum.clean_steps += f.clean_steps;
        sum.clean_wall_s += f.clean_wall_s;
      }
    }
  }
  std::printf("%10s %7s %16s %12s %10s %10s %12s %10s %12s %8s\n", "particles", "threads",
              "particle-steps/s", "ns/p-step", "contacts/p", "pairs/p", "state B/p", "B/pair", "RSS B/p",
              "steal %");
  for (const BenchFigures& f : best) {
    std::printf("%10zu %7d %16.4g %12.2f %10.2f %10.2f %12.0f %10.1f %12.0f %8.1f\n", f.particles, f.threads,
                f.particle_steps_per_s, 1e9 / f.particle_steps_per_s, f.contacts_per_particle,
                f.pairs_per_particle, f.state_bytes_per_particle, f.bytes_per_pair,
                f.rss_bytes_per_particle, 100.0 * f.steal_share);
  }
  double merge_low = std::numeric_limits<double>::infinity(), merge_high = 0.0;
  for (const BenchFigures& f : best) {
    merge_low = std::min(merge_low, f.merge_bytes_per_pair);
    merge_high = std::max(merge_high, f.merge_bytes_per_pair);
  }
  std::printf("B/pair leaves out the partial builds' second body list (the merge's buffer): %.1f to %.1f B a pair more\n",
              merge_low, merge_high);
  printScaling(best, speeds, beds.size(), threads);
  if (slice > 0) printCleanScaling(clean, beds.size(), threads);
  return 0;
}

}  // namespace crater
