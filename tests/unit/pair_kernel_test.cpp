// The batched, branch-free pair kernel (core/pair_kernel.hpp) against a pair-at-a-time
// evaluation written from the contact law's own functions (contact_law.hpp, the code the wall
// loop and the analytic tests use): every pair state (apart, first step of a contact,
// touching, clipped, sliding, the first step apart after a loaded contact), both friction
// caps, with and without the edge corrections; through the bodies' record window (the
// eight-lane kernel on AVX-512 machines), the same bits as from the arrays. And what a
// frictionless scene does not pay for: no tangential history, no torques.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <tuple>

#include "core/pair_kernel.hpp"
#include "core/world.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

struct Reference {
  double fx = 0, fy = 0, tangential = 0, normal = 0, normal_dissipation = 0, slip_dissipation = 0;
  double xi = 0;
  std::uint8_t touching = kPairApart;
  bool contact = false;
  double since = -1.0;  ///< apart: the time since the contact ended [s] (< 0: not closing)
};

// One pair, one branch per case, as the force loop did it before the kernel was batched.
Reference referencePair(const Particles& p, std::uint32_t a, std::uint32_t b, double gamma, double xi,
                        std::uint8_t touching, const ContactLaw& law, double dt) {
  Reference out;
  out.xi = xi;
  const double dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a];
  const double reach = p.radius[a] + p.radius[b];
  const double d = std::sqrt(dx * dx + dy * dy);
  const double nx = dx / d, ny = dy / d;
  const double approach = (p.vx[a] - p.vx[b]) * nx + (p.vy[a] - p.vy[b]) * ny;
  if (d >= reach) {
    const double since = sinceEdge(d - reach, -approach, dt, law.onset_correction);
    out.since = since;
    if (touching == kPairLoaded && since >= 0.0) {
      const double f = edgeSpringForce(law.kn, since, -approach, dt);
      out.fx = -f * nx;
      out.fy = -f * ny;
    }
    out.xi = 0.0;
    return out;
  }
  out.contact = true;
  const double delta = reach - d;
  const double vn = (p.vx_pred[a] - p.vx_pred[b]) * nx + (p.vy_pred[a] - p.vy_pred[b]) * ny;
  ContactForce f;
  normalForce(law, gamma, delta, vn, dt, touching == kPairApart ? approach : 0.0, f);
  out.touching = f.normal > 0.0 ? kPairLoaded : kPairClipped;
  out.fx = -f.normal * nx;
  out.fy = -f.normal * ny;
  if (law.mu > 0.0) {
    const double vt = -(p.vx[a] - p.vx[b]) * ny + (p.vy[a] - p.vy[b]) * nx +
                      p.omega[a] * p.radius[a] + p.omega[b] * p.radius[b];
    tangentialForce(law, delta, vt, dt, out.xi, f);
    out.fx += -f.tangential * ny;
    out.fy += f.tangential * nx;
    out.tangential = f.tangential;
    out.slip_dissipation = f.slip_dissipation;
  }
  out.normal = f.normal;
  out.normal_dissipation = f.normal_dissipation;
  return out;
}

// |got - want| within a few ulps of the pair's force scale (the kernel multiplies by
// reciprocals where the reference divides).
void expectClose(double got, double want, double scale, const char* what, std::size_t k) {
  EXPECT_NEAR(got, want, 1e-12 * scale + 1e-300) << what << " of pair " << k;
}

void checkLaw(const ContactLaw& law, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double dt = 1e-7, r = 0.5e-3;
  Particles p;
  PairList list;
  std::vector<double> xi0;
  std::vector<std::uint8_t> state0;
  constexpr int kPairs = 3 * static_cast<int>(kPairBatch) + 17;  // several batches and a part
  for (int k = 0; k < kPairs; ++k) {
    // Gaps from -30 % (overlap) to +10 % of a radius; tiny overlaps a dashpot can clip; and
    // tiny gaps, up to 5e-8 m, that a pair parting at the speeds below (up to 2 m/s each way)
    // opened within the step, so that the contact edges meet every case.
    const double kind = u(rng);
    const double gap = kind < 0.6    ? (u(rng) * 0.4 - 0.3) * r
                       : kind < 0.75 ? -1e-6 * u(rng) * r
                                     : 1e-4 * u(rng) * r;
    const double angle = 2.0 * M_PI * u(rng);
    const double rb = r * (0.5 + u(rng));
    const double d = r + rb + gap;
    const auto a = p.add({.x = 0.1 * k, .y = 0.0, .vx = 4 * u(rng) - 2, .vy = 4 * u(rng) - 2,
                          .omega = 2000 * u(rng) - 1000, .radius = r}, 1e-3);
    const auto b = p.add({.x = 0.1 * k + d * std::cos(angle), .y = d * std::sin(angle),
                          .vx = 4 * u(rng) - 2, .vy = 4 * u(rng) - 2, .omega = 2000 * u(rng) - 1000,
                          .radius = rb}, 1e-3);
    list.push(a, b, 20.0 * u(rng));  // dashpots [kg/s] up to 40x a grain pair's
    const auto state = static_cast<std::uint8_t>(std::min(2.0, std::floor(3.0 * u(rng))));
    list.touching.back() = state;
    // Some springs far beyond the Coulomb cap (sliding), some within it (sticking).
    list.xi.back() = state == kPairApart ? 0.0 : (u(rng) - 0.5) * (u(rng) < 0.5 ? 1e-3 : 1e-7);
    xi0.push_back(list.xi.back());
    state0.push_back(state);
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.vx_pred[k] = p.vx[k] + 0.3 * (u(rng) - 0.5);
    p.vy_pred[k] = p.vy[k] + 0.3 * (u(rng) - 0.5);
  }
  const BodyArrays bodies(p);
  const PairArrays pairs(list);
  // The same pairs through the record window too: on AVX-512 machines that is the
  // eight-lane kernel (pair_kernel_lanes.hpp), which must give the scalar loop's bits in
  // every state.
  PairList through_window = list;
  BodyRecordWindow window;
  const BodyArrays windowed(p, &window);
  const PairArrays window_pairs(through_window);
  PairBatch batch, lanes;
  std::int64_t contacts = 0, want_contacts = 0;
  int onsets = 0, edges = 0, edges_within_step = 0, slides = 0, clipped = 0;
  for (std::size_t begin = 0; begin < list.size(); begin += kPairBatch) {
    const std::size_t count = std::min(kPairBatch, list.size() - begin);
    contacts += law.mu > 0 ? evaluatePairBatch<true>(bodies, pairs, begin, count, law, dt, batch)
                           : evaluatePairBatch<false>(bodies, pairs, begin, count, law, dt, batch);
    const std::int64_t lane_contacts =
        law.mu > 0 ? evaluatePairBatch<true>(windowed, window_pairs, begin, count, law, dt, lanes)
                   : evaluatePairBatch<false>(windowed, window_pairs, begin, count, law, dt, lanes);
    std::int64_t batch_contacts = 0;
    for (std::size_t q = 0; q < count; ++q) batch_contacts += list.touching[begin + q] != kPairApart;
    EXPECT_EQ(lane_contacts, batch_contacts);
    for (std::size_t q = 0; q < count; ++q) {
      const std::size_t k = begin + q;
      for (const auto& [got, want, what] :
           {std::tuple{lanes.fx[q], batch.fx[q], "fx"}, {lanes.fy[q], batch.fy[q], "fy"},
            {lanes.torque_a[q], batch.torque_a[q], "torque_a"}, {lanes.torque_b[q], batch.torque_b[q], "torque_b"},
            {lanes.normal[q], batch.normal[q], "normal"},
            {lanes.normal_dissipation[q], batch.normal_dissipation[q], "normal dissipation"},
            {lanes.slip_dissipation[q], batch.slip_dissipation[q], "slip dissipation"},
            {lanes.overlap[q], batch.overlap[q], "overlap"},
            {lanes.smaller_radius[q], batch.smaller_radius[q], "smaller radius"},
            {through_window.xi[k], list.xi[k], "xi"}}) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want))
            << what << " of pair " << k << " through the window: " << got << " against " << want;
      }
      EXPECT_EQ(through_window.touching[k], list.touching[k]) << "state of pair " << k << " through the window";
    }
    for (std::size_t q = 0; q < count; ++q) {
      const std::size_t k = begin + q;
      const Reference want = referencePair(p, list.i[k], list.j[k], list.gamma[k], xi0[k], state0[k], law, dt);
      const double scale = law.kn * r;
      want_contacts += want.contact;
      onsets += want.contact && state0[k] == kPairApart;
      const bool edge = !want.contact && (want.fx != 0.0 || want.fy != 0.0);
      edges += edge;
      edges_within_step += edge && want.since < dt;
      slides += want.slip_dissipation > 0.0;
      clipped += want.contact && want.touching == kPairClipped;
      expectClose(batch.fx[q], want.fx, scale, "fx", k);
      expectClose(batch.fy[q], want.fy, scale, "fy", k);
      expectClose(batch.normal[q], want.normal, scale, "normal", k);
      expectClose(batch.torque_a[q], p.radius[list.i[k]] * want.tangential, scale * r, "torque on a", k);
      expectClose(batch.torque_b[q], p.radius[list.j[k]] * want.tangential, scale * r, "torque on b", k);
      expectClose(batch.normal_dissipation[q], want.normal_dissipation, scale * r, "normal dissipation", k);
      expectClose(batch.slip_dissipation[q], want.slip_dissipation, scale * r, "slip dissipation", k);
      if (law.mu > 0) expectClose(list.xi[k], want.xi, r, "xi", k);
      EXPECT_EQ(list.touching[k], want.touching) << "state of pair " << k;
    }
  }
  EXPECT_EQ(contacts, want_contacts);
  // The sample covers every case (the counts are of the reference's cases).
  EXPECT_GT(onsets, 10);
  EXPECT_GT(clipped, 5);
  if (law.onset_correction) {
    EXPECT_GT(edges, 5);
    EXPECT_GT(edges_within_step, 5) << "contacts that ended within the step, their impulse from the time since";
  }
  if (law.mu > 0) {
    EXPECT_GT(slides, 10);
  }
}

TEST(PairKernel, MatchesThePairAtATimeLawInEveryState) {
  checkLaw(test::makeLaw(0.5, 0.5), 1);
  checkLaw(test::makeLaw(0.5, 0.5, FrictionCap::kTotal), 2);
  checkLaw(test::makeLaw(0.9, 0.0), 3);
  ContactLaw no_edges = test::makeLaw(0.3, 0.8);
  no_edges.onset_correction = false;
  checkLaw(no_edges, 4);
  checkLaw(test::makeLaw(1.0, 0.5), 5);  // e = 1: loaded springs part, edge impulses
}

TEST(PairKernel, FrictionlessWorldKeepsNoHistoryAndFormsNoTorque) {
  WorldConfig config = test::makeConfig(test::makeLaw(0.6, 0.0), 0.02, /*gravity=*/true);
  config.walls = test::boxWalls(0.02, 0.03, true, true, true, true);
  World world(config);
  std::vector<double> spins;
  for (int row = 0; row < 10; ++row) {
    for (int col = 0; col < 12; ++col) {
      spins.push_back(37.0 * (row - col));
      world.add({.x = 0.6e-3 + col * 1.01e-3, .y = 0.51e-3 + row * 1.01e-3, .vx = 0.3 * (row % 3 - 1),
                 .vy = -0.5, .omega = spins.back(), .radius = 0.5e-3});
    }
  }
  world.start();
  std::int64_t most_contacts = 0;
  for (int k = 0; k < 20000; ++k) {
    world.step();
    most_contacts = std::max(most_contacts, world.lastForces().contacts);
  }
  ASSERT_GT(most_contacts, 30);
  const NeighbourSearch& nb = world.neighbours();
  for (const PairList* list : {&nb.bodyPairs(), &nb.largePairs(), &nb.smallWallPairs(), &nb.largeWallPairs()}) {
    EXPECT_TRUE(list->xi.empty()) << "a frictionless list keeps no tangential history";
  }
  const Particles& p = world.particles();
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(p.sums[k].torque, 0.0);
    EXPECT_EQ(p.omega[k], spins[p.id[k]]) << "a spin changes only by a torque";
  }
  const EnergyReport e = world.energy();  // the balance holds without the friction terms
  EXPECT_EQ(e.dissipated_friction, 0.0);
  EXPECT_LT(std::abs(e.residual), 1e-3 * (e.kinetic + e.dissipated_normal));
  World copy(config);
  copy.restore(world.exportState());
  for (int k = 0; k < 2000; ++k) {
    world.step();
    copy.step();
  }
  EXPECT_EQ(copy.stateHash(), world.stateHash());
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// addBatchStats' definition: lane l sums pairs k = l (mod 8) in order, the lanes are then
// added in order, and the worst overlap is the first pair that has the largest ratio.
PairBlockStats referenceStats(const PairBatch& r, std::size_t begin, std::size_t count, PairBlockStats s) {
  double normal[8] = {}, slip[8] = {}, top[8] = {};
  for (std::size_t k = 0; k < count; ++k) {
    normal[k % 8] += r.normal_dissipation[k];
    slip[k % 8] += r.slip_dissipation[k];
    top[k % 8] = std::max(top[k % 8], r.overlap[k] / r.smaller_radius[k]);
  }
  double batch_top = 0.0;
  for (int l = 0; l < 8; ++l) {
    s.normal_dissipation += normal[l];
    s.slip_dissipation += slip[l];
    batch_top = std::max(batch_top, top[l]);
  }
  for (std::size_t k = 0; k < count && batch_top > s.worst; ++k) {
    if (r.overlap[k] / r.smaller_radius[k] == batch_top) {
      s.worst = batch_top;
      s.worst_pair = begin + k;
    }
  }
  return s;
}

TEST(PairKernel, BatchStatisticsAddInTheirDefinedOrder) {
  // Every batch length, values over 20 orders of magnitude (so that the order of the
  // additions shows in the bits), signed zeros, the odd NaN overlap and NaN or tiny radius,
  // and a worst so far just below and at the batch's largest ratio, where the test for
  // batches that may raise it (mayRaiseWorst) must and must not let the ratios through.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PairBatch batch;
  for (std::size_t count = 1; count <= kPairBatch; ++count) {
    for (std::size_t k = 0; k < count; ++k) {
      const double scale = std::pow(10.0, -20.0 * u(rng));
      batch.normal_dissipation[k] = k % 5 == 0 ? -0.0 : (u(rng) - 0.2) * scale;
      batch.slip_dissipation[k] = k % 3 == 0 ? 0.0 : u(rng) * scale;
      // A tiny radius in every other batch only: its ratio is the batch's largest, and the
      // others' largest falls on any lane.
      const bool tiny = count % 2 == 0 && k % 37 == 6;
      batch.smaller_radius[k] = k % 31 == 5 ? std::nan("") : (tiny ? 1e-120 : 1e-3 * (0.5 + u(rng)));
      batch.overlap[k] = k % 7 == 0 ? 0.0 : (k % 29 == 3 ? std::nan("") : 1e-4 * u(rng));
    }
    double largest = 0.0;
    for (std::size_t k = 0; k < count; ++k) largest = std::max(largest, batch.overlapRatio(k));
    PairBlockStats before;
    before.normal_dissipation = 1e-3 * u(rng);
    before.slip_dissipation = 1e-9 * u(rng);
    const double worst_so_far[4] = {0.0, 0.05, std::nextafter(largest, 0.0), largest};
    before.worst = worst_so_far[count % 4];
    before.worst_pair = 12345;
    PairBlockStats got = before;
    addBatchStats(batch, 1024, count, got);
    const PairBlockStats want = referenceStats(batch, 1024, count, before);
    ASSERT_EQ(bits(got.normal_dissipation), bits(want.normal_dissipation)) << count << " pairs";
    ASSERT_EQ(bits(got.slip_dissipation), bits(want.slip_dissipation)) << count << " pairs";
    ASSERT_EQ(bits(got.worst), bits(want.worst)) << count << " pairs";
    ASSERT_EQ(got.worst_pair, want.worst_pair) << count << " pairs";
  }
}

}  // namespace
}  // namespace crater
