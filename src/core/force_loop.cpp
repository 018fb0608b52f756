#include "core/force_loop.hpp"

#include <algorithm>
#include <cmath>

#include "core/pair_kernel.hpp"

namespace crater {
namespace {

constexpr std::uint8_t kApart = kPairApart, kLoaded = kPairLoaded, kClipped = kPairClipped;

// Frictionless scenes take the kFriction = false instance: no tangential work at all.
template <bool kFriction>
void pairLoop(Particles& particles, PairList& pairs, const ContactLaw& law, double dt,
              ForceStats& stats) {
  const BodyArrays p(particles);
  const std::size_t n = pairs.size();
  const std::uint32_t* __restrict pi = pairs.i.data();
  const std::uint32_t* __restrict pj = pairs.j.data();
  const double* __restrict gamma = pairs.gamma.data();
  double* __restrict xi = pairs.xi.data();
  std::uint8_t* __restrict touching = pairs.touching.data();
  double normal_dissipation = 0.0, slip_dissipation = 0.0, worst = stats.max_overlap_ratio;
  std::int64_t contacts = 0;
  std::size_t worst_pair = n;
  for (std::size_t block = 0; block < n; block += kPairBlock) {
    const std::size_t end = std::min(n, block + kPairBlock);
    double block_normal = 0.0, block_slip = 0.0;
    for (std::size_t k = block; k < end; ++k) {
      const std::uint32_t a = pi[k], b = pj[k];
      const PairForce f = evaluatePair<kFriction>(p, a, b, gamma[k], xi[k], touching[k], law, dt);
      if (f.kind == PairForce::kNone) continue;
      p.fx[a] += f.fx;
      p.fy[a] += f.fy;
      p.fx[b] -= f.fx;
      p.fy[b] -= f.fy;
      if (f.kind == PairForce::kEdge) continue;
      if constexpr (kFriction) {
        p.torque[a] += f.torque_a;
        p.torque[b] += f.torque_b;
        block_slip += f.slip_dissipation;
      }
      p.contact_force[a] += f.normal;
      p.contact_force[b] += f.normal;
      block_normal += f.normal_dissipation;
      ++contacts;
      if (f.overlap_ratio > worst) {
        worst = f.overlap_ratio;
        worst_pair = k;
      }
    }
    normal_dissipation += block_normal;
    slip_dissipation += block_slip;
  }
  stats.normal_dissipation += normal_dissipation;
  stats.slip_dissipation += slip_dissipation;
  stats.contacts += contacts;
  if (worst_pair < n) stats.note(worst, pi[worst_pair], pj[worst_pair]);
}

template <bool kFriction>
void wallLoop(Particles& p, PairList& pairs, const Walls& walls, const ContactLaw& law, double dt,
              ForceStats& stats) {
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t a = pairs.i[k];
    const int w = static_cast<int>(pairs.j[k]);
    const double delta = p.radius[a] - walls.distance(w, p.x[a], p.y[a]);
    const auto [nx, ny] = Walls::normal(w);  // from the body towards the wall
    const double vn = p.vx_pred[a] * nx + p.vy_pred[a] * ny;
    if (delta <= 0.0) {
      const double parting = -(p.vx[a] * nx + p.vy[a] * ny);
      const double since = sinceEdge(-delta, parting, dt, law.onset_correction);
      if (pairs.touching[k] == kLoaded && since >= 0.0) {
        const double f = edgeSpringForce(law.kn, since, parting, dt);
        p.fx[a] -= f * nx;
        p.fy[a] -= f * ny;
      }
      if constexpr (kFriction) pairs.xi[k] = 0.0;
      pairs.touching[k] = kApart;
      continue;
    }
    ContactForce f;
    const double onset_speed = pairs.touching[k] == kApart ? p.vx[a] * nx + p.vy[a] * ny : 0.0;
    normalForce(law, pairs.gamma[k], delta, vn, dt, onset_speed, f);
    pairs.touching[k] = f.normal > 0.0 ? kLoaded : kClipped;
    double fxa = -f.normal * nx, fya = -f.normal * ny;
    if constexpr (kFriction) {
      const double vt = -p.vx[a] * ny + p.vy[a] * nx + p.omega[a] * p.radius[a];
      tangentialForce(law, delta, vt, dt, pairs.xi[k], f);
      fxa += -f.tangential * ny;
      fya += f.tangential * nx;
      p.torque[a] += p.radius[a] * f.tangential;
      stats.slip_dissipation += f.slip_dissipation;
    }
    p.fx[a] += fxa;
    p.fy[a] += fya;
    p.contact_force[a] += f.normal;
    stats.normal_dissipation += f.normal_dissipation;
    ++stats.contacts;
    stats.note(delta / p.radius[a], a, -1 - w);
  }
}

}  // namespace

void addPairForces(Particles& p, PairList& pairs, const ContactLaw& law, double dt,
                   ForceStats& stats) {
  if (law.mu > 0.0) {
    pairLoop<true>(p, pairs, law, dt, stats);
  } else {
    pairLoop<false>(p, pairs, law, dt, stats);
  }
}

void addWallForces(Particles& p, PairList& pairs, const Walls& walls, const ContactLaw& law,
                   double dt, ForceStats& stats) {
  if (law.mu > 0.0) {
    wallLoop<true>(p, pairs, walls, law, dt, stats);
  } else {
    wallLoop<false>(p, pairs, walls, law, dt, stats);
  }
}

double pairElasticEnergy(const Particles& p, const PairList& pairs, const ContactLaw& law) {
  double energy = 0.0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t a = pairs.i[k], b = pairs.j[k];
    const double dx = p.x[b] - p.x[a];
    const double dy = p.y[b] - p.y[a];
    const double delta = p.radius[a] + p.radius[b] - std::sqrt(dx * dx + dy * dy);
    if (delta > 0.0) energy += contactElasticEnergy(law, delta, pairs.xi[k]);
  }
  return energy;
}

double wallElasticEnergy(const Particles& p, const PairList& pairs, const Walls& walls,
                         const ContactLaw& law) {
  double energy = 0.0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t a = pairs.i[k];
    const double delta = p.radius[a] - walls.distance(static_cast<int>(pairs.j[k]), p.x[a], p.y[a]);
    if (delta > 0.0) energy += contactElasticEnergy(law, delta, pairs.xi[k]);
  }
  return energy;
}

}  // namespace crater
