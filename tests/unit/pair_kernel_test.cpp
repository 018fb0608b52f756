// The one contact law (core/contact_law.hpp) through the batched pair kernel
// (core/pair_kernel.hpp), held to two references in every pair state (apart, first step of a
// contact, touching, clipped, sliding, the first step apart after a loaded contact), both
// friction caps, with and without the edge corrections:
// - every backend of the wide type this build targets (scalar, AVX2, AVX-512), from the
//   arrays and through the bodies' record window, gives the scalar backend's bits exactly;
// - the scalar backend agrees, to rounding, with a pair-at-a-time evaluation written here
//   from the seed's equations with one branch per case (divisions where the kernel
//   multiplies by reciprocals).
// And what a frictionless scene does not pay for: no tangential history, no torques.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <tuple>
#include <vector>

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

// The time since a contact edge from the overlap (or gap) `delta` made at drift speed
// `speed` (< 0: not moving in that sense), and the spring impulse k v (s - dt/2)^2 / (2 dt)
// the sample misses there (contact_law.hpp's header).
double sinceEdge(double delta, double speed, double dt, bool correction) {
  if (!correction || !(speed > 0.0)) return -1.0;
  return std::min(delta / speed, dt);
}
double edgeSpringForce(double kn, double since, double speed, double dt) {
  const double s = since - 0.5 * dt;
  return kn * speed * s * s / (2.0 * dt);
}

// A touching pair under contact.damping: lammps, as gran/hooke/history's compute() does it
// in 2D: F_n = k_n delta + gamma v_n on the drift (half-step) velocity, unclipped; xi += v_t
// dt; the trial force -(k_t xi + gamma_t v_t), gamma_t = gamma gamma_t / gamma_n; above
// mu |F_n| it is scaled to it, and xi = s (xi + gamma_t v_t / k_t) - gamma_t v_t / k_t.
Reference lammpsReferencePair(const Particles& p, std::uint32_t a, std::uint32_t b, double gamma, double xi,
                              const ContactLaw& law, double dt, double nx, double ny, double delta,
                              double approach, Reference out) {
  const double elastic = law.kn * delta;
  const double force = elastic + gamma * approach;
  out.normal = std::abs(force);
  out.normal_dissipation = (force - elastic) * approach * dt;
  out.touching = force > 0.0 ? kPairLoaded : kPairClipped;
  out.fx = -force * nx;
  out.fy = -force * ny;
  if (law.mu > 0.0) {
    const double vt = -(p.vx[a] - p.vx[b]) * ny + (p.vy[a] - p.vy[b]) * nx +
                      p.omega[a] * p.radius[a] + p.omega[b] * p.radius[b];
    const double gamma_t = gamma * law.gamma_t / law.gamma_n;
    out.xi = xi + vt * dt;
    double fs = -(law.kt * out.xi + gamma_t * vt);
    const double fn = law.mu * std::abs(force);
    out.slip_dissipation = gamma_t * vt * vt * dt;
    if (std::abs(fs) > fn) {
      if (out.xi != 0.0) {
        const double grown = out.xi;
        out.xi = fn / std::abs(fs) * (out.xi + gamma_t * vt / law.kt) - gamma_t * vt / law.kt;
        fs *= fn / std::abs(fs);
        out.slip_dissipation = fn * std::abs(grown - out.xi);
      } else {
        fs = 0.0;
      }
    }
    out.tangential = fs;
    out.fx += -fs * ny;
    out.fy += fs * nx;
  }
  return out;
}

// One pair, one branch per case, seed eqs. 1-3 with the edge corrections.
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
  if (law.lammps) return lammpsReferencePair(p, a, b, gamma, xi, law, dt, nx, ny, delta, approach, out);
  const double vn = (p.vx_pred[a] - p.vx_pred[b]) * nx + (p.vy_pred[a] - p.vy_pred[b]) * ny;
  double elastic = law.kn * delta, dashpot_speed = vn;
  const double since = touching == kPairApart ? sinceEdge(delta, approach, dt, law.onset_correction) : -1.0;
  if (since >= 0.0) {
    elastic += edgeSpringForce(law.kn, since, approach, dt);
    dashpot_speed = vn * (0.5 + since / dt);
  }
  out.normal = std::max(0.0, elastic + gamma * dashpot_speed);
  out.normal_dissipation = (out.normal - elastic) * vn * dt;
  out.touching = out.normal > 0.0 ? kPairLoaded : kPairClipped;
  out.fx = -out.normal * nx;
  out.fy = -out.normal * ny;
  if (law.mu > 0.0) {
    const double vt = -(p.vx[a] - p.vx[b]) * ny + (p.vy[a] - p.vy[b]) * nx +
                      p.omega[a] * p.radius[a] + p.omega[b] * p.radius[b];
    out.xi += vt * dt;
    const double cap = law.mu * (law.cap == FrictionCap::kElastic ? law.kn * delta : out.normal);
    if (law.kt * std::abs(out.xi) > cap) {
      const double kept = cap / law.kt;
      out.slip_dissipation = cap * (std::abs(out.xi) - kept);
      out.xi = std::copysign(kept, out.xi);
    }
    out.tangential = -law.kt * out.xi;
    out.fx += -out.tangential * ny;
    out.fy += out.tangential * nx;
  }
  return out;
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// What a backend makes of the pairs: every batch's results, the contacts and the history.
struct Outcome {
  std::vector<PairBatch> batches;
  std::vector<std::int64_t> contacts;
  PairList list;
};

// One batch through backend B with the law's friction instance and damping type, as
// evaluatePairBatch chooses them for the build's own backend.
template <class B, bool kFriction>
std::int64_t batchOf(const BodyArrays& bodies, const PairArrays& q, std::size_t begin, std::size_t count,
                     const ContactLaw& law, double dt, PairBatch& out) {
  if (law.hertz) return evaluatePairBatchWith<B, kFriction, HertzNormal>(bodies, q, begin, count, law, dt, out);
  return law.lammps ? evaluatePairBatchWith<B, kFriction, LammpsNormal>(bodies, q, begin, count, law, dt, out)
                    : evaluatePairBatchWith<B, kFriction, LinearNormal>(bodies, q, begin, count, law, dt, out);
}

template <class B>
Outcome runBackend(Particles& p, const PairList& pairs, const ContactLaw& law, double dt, bool window) {
  Outcome o;
  o.list = pairs;
  BodyRecordWindow records;
  const BodyArrays bodies(p, window ? &records : nullptr);
  const PairArrays q(o.list);
  for (std::size_t begin = 0; begin < o.list.size(); begin += kPairBatch) {
    const std::size_t count = std::min(kPairBatch, o.list.size() - begin);
    o.batches.emplace_back();
    o.contacts.push_back(law.mu > 0 ? batchOf<B, true>(bodies, q, begin, count, law, dt, o.batches.back())
                                    : batchOf<B, false>(bodies, q, begin, count, law, dt, o.batches.back()));
  }
  return o;
}

// Every output of `got` has the bits of `want`'s.
void expectSameBits(const Outcome& got, const Outcome& want, const std::string& what) {
  ASSERT_EQ(got.batches.size(), want.batches.size());
  EXPECT_EQ(got.contacts, want.contacts) << what;
  for (std::size_t n = 0; n < want.batches.size(); ++n) {
    const PairBatch& g = got.batches[n];
    const PairBatch& w = want.batches[n];
    const std::size_t count = std::min(kPairBatch, want.list.size() - n * kPairBatch);
    for (std::size_t q = 0; q < count; ++q) {
      const std::size_t k = n * kPairBatch + q;
      for (const auto& [a, b, field] :
           {std::tuple{g.fx[q], w.fx[q], "fx"}, {g.fy[q], w.fy[q], "fy"},
            {g.torque_a[q], w.torque_a[q], "torque_a"}, {g.torque_b[q], w.torque_b[q], "torque_b"},
            {g.normal[q], w.normal[q], "normal"},
            {g.normal_dissipation[q], w.normal_dissipation[q], "normal dissipation"},
            {g.slip_dissipation[q], w.slip_dissipation[q], "slip dissipation"},
            {g.overlap[q], w.overlap[q], "overlap"}, {g.smaller_radius[q], w.smaller_radius[q], "smaller radius"}}) {
        EXPECT_EQ(bits(a), bits(b)) << field << " of pair " << k << ", " << what << ": " << a << " against " << b;
      }
      if (!want.list.xi.empty()) {
        EXPECT_EQ(bits(got.list.xi[k]), bits(want.list.xi[k])) << "xi of pair " << k << ", " << what;
      }
      EXPECT_EQ(got.list.touching[k], want.list.touching[k]) << "state of pair " << k << ", " << what;
    }
  }
}

// |got - want| within a few ulps of the pair's force scale (the kernel multiplies by
// reciprocals where the reference divides).
void expectClose(double got, double want, double scale, const char* what, std::size_t k) {
  EXPECT_NEAR(got, want, 1e-12 * scale + 1e-300) << what << " of pair " << k;
}

// The Hertz law's normal force of every touching pair that was touching before (no edge
// terms), written here from the formula: max(0, (4/3) E* sqrt(R*) delta^(3/2) + gamma
// (R* delta)^(1/4) v_n), v_n the predicted approach speed.
void checkHertzForces(const Particles& p, const PairList& list, const std::vector<std::uint8_t>& state0,
                      const ContactLaw& law, const Outcome& scalar) {
  int checked = 0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::uint32_t a = list.i[k], b = list.j[k];
    const double dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a], d = std::hypot(dx, dy);
    const double delta = p.radius[a] + p.radius[b] - d;
    if (delta <= 0.0 || state0[k] == kPairApart) continue;
    const double vn = ((p.vx_pred[a] - p.vx_pred[b]) * dx + (p.vy_pred[a] - p.vy_pred[b]) * dy) / d;
    const double r_star = p.radius[a] * p.radius[b] / (p.radius[a] + p.radius[b]);
    const double spring = law.hertz_modulus * std::sqrt(r_star) * std::pow(delta, 1.5);
    const double dashpot = list.gamma[k] * std::pow(r_star * delta, 0.25) * vn;
    const double want = std::max(0.0, spring + dashpot);
    const double got = scalar.batches[k / kPairBatch].normal[k % kPairBatch];
    // delta = r_a + r_b - d of bodies up to 40 m from the origin carries ~1e-11 of its own
    // size in rounding, which the force inherits: 1e-9 of the terms' size allows for it.
    EXPECT_NEAR(got, want, 1e-9 * (spring + std::abs(dashpot)) + 1e-300) << "pair " << k;
    ++checked;
  }
  EXPECT_GT(checked, 100);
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
  // The scalar backend, pair at a time, is the reference of the others: each backend this
  // build targets, from the arrays and through the record window, must give its bits.
  const Outcome scalar = runBackend<ScalarBackend>(p, list, law, dt, false);
  expectSameBits(runBackend<ScalarBackend>(p, list, law, dt, true), scalar, "scalar through the window");
#if defined(__AVX2__)
  expectSameBits(runBackend<Avx2Backend>(p, list, law, dt, false), scalar, "AVX2");
  expectSameBits(runBackend<Avx2Backend>(p, list, law, dt, true), scalar, "AVX2 through the window");
#endif
#if defined(__AVX512F__)
  expectSameBits(runBackend<Avx512Backend>(p, list, law, dt, false), scalar, "AVX-512");
  expectSameBits(runBackend<Avx512Backend>(p, list, law, dt, true), scalar, "AVX-512 through the window");
#endif
  expectSameBits(runBackend<WideBackend>(p, list, law, dt, true), scalar, "the build's backend");
  if (law.hertz) {
    checkHertzForces(p, list, state0, law, scalar);
    return;
  }
  std::int64_t contacts = 0, want_contacts = 0;
  int onsets = 0, edges = 0, edges_within_step = 0, slides = 0, clipped = 0;
  for (std::size_t begin = 0; begin < list.size(); begin += kPairBatch) {
    const std::size_t count = std::min(kPairBatch, list.size() - begin);
    const PairBatch& batch = scalar.batches[begin / kPairBatch];
    contacts += scalar.contacts[begin / kPairBatch];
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
      if (law.mu > 0) expectClose(scalar.list.xi[k], want.xi, r, "xi", k);
      EXPECT_EQ(scalar.list.touching[k], want.touching) << "state of pair " << k;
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

TEST(PairKernel, LammpsDampingMatchesGranHookeHistoryPairAtATime) {
  // contact.damping: lammps (world_setup.cpp sets these): the pairs' random dashpots stand
  // for m* gamma_n; gamma_t / gamma_n = 0.5.
  ContactLaw law = test::makeLaw(0.5, 0.5, FrictionCap::kTotal);
  law.lammps = true;
  law.gamma_n = 2.0e5;
  law.gamma_t = 1.0e5;
  law.onset_correction = false;
  checkLaw(law, 6);
  law.mu = 0.0;  // the frictionless instance
  checkLaw(law, 7);
}

// The Hertz law (contact.model: hertz) on every backend gives the scalar backend's bits,
// with and without friction, and its normal force is the formula's.
TEST(PairKernel, HertzBackendsGiveTheScalarBits) {
  for (const double mu : {0.5, 0.0}) {
    ContactLaw law = test::makeLaw(0.5, mu);
    law.hertz = true;
    law.hertz_modulus = 4.0 / 3.0 * 3.4e10;
    law.mindlin = 8.0 * 1.47e10;
    law.alpha = 0.57;
    checkLaw(law, mu > 0 ? 11 : 12);
  }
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
