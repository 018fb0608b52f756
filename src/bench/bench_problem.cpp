#include "bench/bench_problem.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <numbers>
#include <string>
#include <unistd.h>

#include "core/errors.hpp"
#include "core/world.hpp"
#include "run/scene_world.hpp"
#include "run/world_setup.hpp"

namespace crater {
namespace {

// Resident set size of this process [B], from /proc/self/statm (pages).
double residentBytes() {
  std::ifstream in("/proc/self/statm");
  double pages_total = 0.0, pages_resident = 0.0;
  in >> pages_total >> pages_resident;
  return pages_resident * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

// The machine's CPU time so far, all CPUs together, and the part of it the hypervisor
// took from them (the 8th number of /proc/stat's "cpu" line) [ticks]. Zeros where there
// is no such file.
struct CpuTicks {
  double total = 0.0, stolen = 0.0;
};
CpuTicks cpuTicks() {
  std::ifstream in("/proc/stat");
  std::string name;
  CpuTicks t;
  if (!(in >> name) || name != "cpu") return t;
  double v = 0.0;
  for (int k = 0; k < 8 && in >> v; ++k) {
    t.total += v;
    if (k == 7) t.stolen = v;
  }
  return t;
}

// Accumulates the ticks of timed stretches and gives the share stolen.
struct StealMeter {
  CpuTicks sum, at;
  void start() { at = cpuTicks(); }
  void stop() {
    const CpuTicks now = cpuTicks();
    sum.total += now.total - at.total;
    sum.stolen += now.stolen - at.stolen;
  }
  double share() const { return sum.total > 0 ? sum.stolen / sum.total : 0.0; }
};

template <class T, class Allocator>
double bytesOf(const std::vector<T, Allocator>& v) {
  return static_cast<double>(v.capacity() * sizeof(T));
}

double pairListBytes(const PairList& p) {
  return bytesOf(p.i) + bytesOf(p.j) + bytesOf(p.gamma) + bytesOf(p.xi) + bytesOf(p.touching);
}

// The height at which a disk of radius r at x would rest on the grains under it: the
// highest centre height that touches one of them [m].
double restingHeight(const std::vector<BodySpec>& grains, double x, double r) {
  double h = r;
  for (const BodySpec& g : grains) {
    const double reach = r + g.radius, dx = g.x - x;
    if (std::abs(dx) < reach) h = std::max(h, g.y + std::sqrt(reach * reach - dx * dx));
  }
  return h;
}

}  // namespace

BenchBed benchBedOf(const SceneDef& scene) {
  if (!scene.domain.present || !scene.bed.present) {
    throw InputError("crater bench needs a scene with a domain and a bed (scenes/bench/reference.yaml)");
  }
  SceneWorld built = buildSceneWorld(scene, {}, /*quiet=*/false);
  const Particles& p = built.world->particles();
  BenchBed bed;
  bed.width = scene.domain.width;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const BodySpec s = p.spec(k, scene.thickness);
    (s.kind == BodyKind::kGrain ? bed.grains : bed.others).push_back(s);
  }
  return bed;
}

BenchBed resizedBed(const BenchBed& base, std::size_t target) {
  BenchBed out;
  const double n = static_cast<double>(base.grains.size());
  if (static_cast<double>(target) < n) {
    out.width = base.width * static_cast<double>(target) / n;
    for (const BodySpec& g : base.grains) {
      if (g.x + g.radius <= out.width) out.grains.push_back(g);
    }
  } else {
    const int copies = std::max(1, static_cast<int>(std::lround(static_cast<double>(target) / n)));
    out.width = base.width * copies;
    for (int c = 0; c < copies; ++c) {
      for (BodySpec g : base.grains) {
        g.x += c * base.width;
        out.grains.push_back(g);
      }
    }
  }
  // The other bodies go to the middle of the new box, as high above the grains there as
  // they were above those under them (the surface is rough: keeping y could start the
  // projectile inside the bed).
  for (BodySpec b : base.others) {
    const double clearance = b.y - restingHeight(base.grains, b.x, b.radius);
    b.x += 0.5 * (out.width - base.width);
    b.y = restingHeight(out.grains, b.x, b.radius) + clearance;
    out.others.push_back(b);
  }
  return out;
}

namespace {

std::unique_ptr<World> benchWorld(const SceneDef& scene, const BenchBed& bed, int threads) {
  WorldConfig config = worldConfigFor(scene);
  config.walls.width = bed.width;
  config.threads = threads;
  auto world = std::make_unique<World>(config);
  for (const BodySpec& g : bed.grains) world->add(g);
  for (const BodySpec& b : bed.others) world->add(b);
  world->start();
  return world;
}

// The figures of a world that ran `steps` timed steps in `wall` seconds, its resident
// memory having grown by rss_added bytes while it was built and warmed up.
BenchFigures benchFigures(const World& world, int threads, std::int64_t steps, double wall, double rss_added,
                          double steal_share) {
  BenchFigures f;
  f.steal_share = steal_share;
  f.particles = world.particles().size();
  const double n = static_cast<double>(f.particles);
  f.threads = threads;
  f.pair_threads = world.pairThreads();
  f.steps = steps;
  f.wall_s = wall;
  f.particle_steps_per_s = wall > 0 ? n * static_cast<double>(steps) / wall : 0.0;
  f.contacts_per_particle = static_cast<double>(world.lastForces().contacts) / n;
  // What the world keeps between steps, from its exported state: the body arrays and the
  // per-body lists, and the pair lists apart.
  const WorldState state = world.exportState();
  const Particles& p = state.particles;
  double body_bytes = bytesOf(p.id) + bytesOf(p.kind) + bytesOf(p.rotation) + bytesOf(state.index_of_id);
  for (const AlignedVector<double>* v : {&p.x, &p.y, &p.vx, &p.vy, &p.vx_pred, &p.vy_pred, &p.omega,
                                       &p.angle, &p.radius, &p.mass, &p.inv_mass, &p.inv_inertia,
                                       &p.gravity_scale}) {
    body_bytes += bytesOf(*v);
  }
  body_bytes += bytesOf(p.sums);
  body_bytes += static_cast<double>(world.recordWindowBytes());  // scratch, but kept
  body_bytes += static_cast<double>(world.neighbours().gridBytes());  // the same
  body_bytes += static_cast<double>(world.neighbours().partialBuildBytes());  // the same
  const NeighbourState& nb = state.neighbours;
  body_bytes += bytesOf(nb.small) + bytesOf(nb.large) + bytesOf(nb.small_ref_x) +
                bytesOf(nb.small_ref_y) + bytesOf(nb.large_ref_x) + bytesOf(nb.large_ref_y);
  // The search keeps the large-body flags wider than the state file's bytes.
  const std::size_t flag_bytes = sizeof(*world.neighbours().driftReference().is_large);
  body_bytes += static_cast<double>(nb.is_large.size() * flag_bytes);
  double pairs = 0.0, pair_bytes = 0.0;
  for (const PairList* list : {&nb.small_pairs, &nb.large_pairs, &nb.small_walls, &nb.large_walls}) {
    pairs += static_cast<double>(list->size());
    pair_bytes += pairListBytes(*list);
  }
  // Scratch that grows with the pairs: the blocks one thread computes for the other.
  pair_bytes += static_cast<double>(world.helpBufferBytes());
  f.pairs_per_particle = pairs / n;
  f.state_bytes_per_particle = body_bytes / n;
  f.bytes_per_pair = pairs > 0 ? pair_bytes / pairs : 0.0;
  f.merge_bytes_per_pair = pairs > 0 ? static_cast<double>(world.neighbours().mergeBufferBytes()) / pairs : 0.0;
  // The growth only: a case that reuses memory an earlier, larger one freed adds none,
  // and the process may give pages back on the way (which once printed as negative bytes).
  f.rss_bytes_per_particle = std::max(0.0, rss_added) / n;
  f.state_hash = world.stateHash();
  return f;
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

BenchFigures runBenchCase(const SceneDef& scene, const BenchBed& bed, int threads,
                          std::int64_t steps, std::int64_t warmup) {
  const double rss_before = residentBytes();
  std::unique_ptr<World> world = benchWorld(scene, bed, threads);
  // advance(), as the run loop steps: the closing half-kick rides on the next step's pass.
  for (std::int64_t k = 0; k < warmup; ++k) world->advance();
  StealMeter steal;
  steal.start();
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < steps; ++k) world->advance();
  world->particles();  // the last pending half-kick belongs to the timed steps
  const double wall = secondsSince(t0);
  steal.stop();
  return benchFigures(*world, threads, steps, wall, residentBytes() - rss_before, steal.share());
}

std::vector<BenchFigures> runInterleavedCases(const SceneDef& scene, const BenchBed& bed,
                                              const std::vector<int>& threads, std::int64_t steps,
                                              std::int64_t warmup, std::int64_t slice) {
  if (slice <= 0) throw std::invalid_argument("runInterleavedCases: slice must be positive");
  std::vector<std::unique_ptr<World>> worlds;
  std::vector<double> rss_added, wall(threads.size(), 0.0);
  std::vector<StealMeter> steal(threads.size());
  for (int t : threads) {
    const double rss_before = residentBytes();
    worlds.push_back(benchWorld(scene, bed, t));
    for (std::int64_t k = 0; k < warmup; ++k) worlds.back()->advance();
    rss_added.push_back(residentBytes() - rss_before);
  }
  // Slice after slice, each world in turn, the order reversed every other slice (ABBA), so
  // that a spell of a shared machine's drift longer than a slice falls on every case alike.
  // A slice in which the hypervisor took no tick from any world's stretch is clean: the
  // speeds over the clean slices alone say what the machine gives when it is not taken.
  std::vector<double> clean_wall(worlds.size(), 0.0);
  std::int64_t done = 0, clean_steps = 0, slices = 0, clean_slices = 0;
  std::vector<double> slice_wall(worlds.size(), 0.0);
  for (std::int64_t s = 0; done < steps; ++s) {
    const std::int64_t count = std::min(slice, steps - done);
    done += count;
    bool clean = true;
    for (std::size_t q = 0; q < worlds.size(); ++q) {
      const std::size_t c = s % 2 == 0 ? q : worlds.size() - 1 - q;
      const double stolen_before = steal[c].sum.stolen;
      steal[c].start();
      const auto t0 = std::chrono::steady_clock::now();
      for (std::int64_t k = 0; k < count; ++k) worlds[c]->advance();
      if (done == steps) worlds[c]->particles();  // the last pending half-kick, as above
      slice_wall[c] = secondsSince(t0);
      wall[c] += slice_wall[c];
      steal[c].stop();
      clean = clean && steal[c].sum.stolen == stolen_before;
    }
    ++slices;
    if (clean) {
      ++clean_slices;
      clean_steps += count;
      for (std::size_t c = 0; c < worlds.size(); ++c) clean_wall[c] += slice_wall[c];
    }
  }
  std::vector<BenchFigures> out;
  for (std::size_t c = 0; c < worlds.size(); ++c) {
    BenchFigures f = benchFigures(*worlds[c], threads[c], steps, wall[c], rss_added[c], steal[c].share());
    f.slices = slices;
    f.clean_slices = clean_slices;
    f.clean_steps = clean_steps;
    f.clean_wall_s = clean_wall[c];
    out.push_back(f);
  }
  return out;
}

}  // namespace crater
