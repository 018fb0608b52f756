#include "io/world_state_codec.hpp"

#include <stdexcept>

namespace crater {
namespace {

// An array cannot hold more elements than the bytes left could carry.
template <class T>
std::vector<T> getVector(BinaryReader& in) {
  return in.getArray<T>(in.remaining() / sizeof(T));
}

// The next array into `v`, whatever its allocator.
template <class Vector>
void readInto(BinaryReader& in, Vector& v) {
  const auto values = getVector<typename Vector::value_type>(in);
  v.assign(values.begin(), values.end());
}

void encodePairs(BinaryWriter& out, const PairList& pairs) {
  out.putArray(pairs.i);
  out.putArray(pairs.j);
  out.putArray(pairs.gamma);
  out.putArray(pairs.xi);
  out.putArray(pairs.touching);
}

PairList decodePairs(BinaryReader& in) {
  PairList pairs;
  readInto(in, pairs.i);
  readInto(in, pairs.j);
  readInto(in, pairs.gamma);
  readInto(in, pairs.xi);
  readInto(in, pairs.touching);
  return pairs;
}

// The arrays of Particles, one list for writing and reading alike, so the two cannot drift.
// The contact sums are kept as four arrays, in the places they had before ContactSums packed
// them: fx, fy and torque after the angle, contact_force last. `sum` gets each field.
template <class P, class Visit, class VisitSum>
void eachParticleArray(P& p, Visit&& visit, VisitSum&& sum) {
  visit(p.id);
  visit(p.kind);
  visit(p.rotation);
  for (auto* v : {&p.x, &p.y, &p.vx, &p.vy, &p.vx_pred, &p.vy_pred, &p.omega, &p.angle}) visit(*v);
  for (double ContactSums::*field : {&ContactSums::fx, &ContactSums::fy, &ContactSums::torque}) {
    sum(field);
  }
  for (auto* v : {&p.radius, &p.mass, &p.inv_mass, &p.inv_inertia, &p.gravity_scale}) visit(*v);
  sum(&ContactSums::contact_force);
  visit(p.material);
}

}  // namespace

void encodeWorldState(BinaryWriter& out, const WorldState& s) {
  eachParticleArray(
      s.particles, [&](const auto& v) { out.putArray(v); },
      [&](double ContactSums::*field) { out.putArray(s.particles.sumColumn(field)); });
  out.putArray(s.index_of_id);
  out.putArray(s.constrained);
  for (double v : {s.dt, s.min_radius, s.time}) out.put(v);
  out.put(s.steps);
  const ForceStats& f = s.last_stats;
  for (double v : {f.normal_dissipation, f.slip_dissipation, f.max_overlap_ratio}) out.put(v);
  out.put(f.worst_i);
  out.put(f.worst_j);
  out.put(f.contacts);
  for (double v : {s.max_overlap_seen, s.dissipated_normal, s.dissipated_friction,
                   s.external_work, s.last_external_work, s.reference_energy}) {
    out.put(v);
  }
  const NeighbourState& n = s.neighbours;
  for (double v : {n.skin, n.large_skin, n.cell_size}) out.put(v);
  out.putArray(n.small);
  out.putArray(n.large);
  out.putArray(n.is_large);
  for (const PairList* list : {&n.small_pairs, &n.large_pairs, &n.small_walls, &n.large_walls}) {
    encodePairs(out, *list);
  }
  for (const std::vector<double>* v : {&n.small_ref_x, &n.small_ref_y, &n.large_ref_x, &n.large_ref_y}) {
    out.putArray(*v);
  }
  out.put(n.small_drift_at_large_build);
  out.put(n.stats.small_builds);
  out.put(n.stats.large_builds);
  out.put(n.carried_drift);
  out.put(n.stats.partial_builds);
}

WorldState decodeWorldState(BinaryReader& in) {
  WorldState s;
  eachParticleArray(
      s.particles,
      [&](auto& v) { readInto(in, v); },
      [&](double ContactSums::*field) {
        const std::vector<double> column = getVector<double>(in);
        // Four arrays of different lengths cannot be one array of sums.
        if (field != &ContactSums::fx && column.size() != s.particles.sums.size()) {
          throw std::out_of_range("contact sum arrays of different lengths");
        }
        s.particles.setSumColumn(field, column);
      });
  s.index_of_id = getVector<std::uint32_t>(in);
  s.constrained = getVector<std::uint32_t>(in);
  s.dt = in.get<double>();
  s.min_radius = in.get<double>();
  s.time = in.get<double>();
  s.steps = in.get<std::int64_t>();
  ForceStats& f = s.last_stats;
  f.normal_dissipation = in.get<double>();
  f.slip_dissipation = in.get<double>();
  f.max_overlap_ratio = in.get<double>();
  f.worst_i = in.get<std::uint32_t>();
  f.worst_j = in.get<std::int64_t>();
  f.contacts = in.get<std::int64_t>();
  for (double* v : {&s.max_overlap_seen, &s.dissipated_normal, &s.dissipated_friction,
                    &s.external_work, &s.last_external_work, &s.reference_energy}) {
    *v = in.get<double>();
  }
  NeighbourState& n = s.neighbours;
  for (double* v : {&n.skin, &n.large_skin, &n.cell_size}) *v = in.get<double>();
  n.small = getVector<std::uint32_t>(in);
  n.large = getVector<std::uint32_t>(in);
  n.is_large = getVector<char>(in);
  for (PairList* list : {&n.small_pairs, &n.large_pairs, &n.small_walls, &n.large_walls}) {
    *list = decodePairs(in);
  }
  for (std::vector<double>* v : {&n.small_ref_x, &n.small_ref_y, &n.large_ref_x, &n.large_ref_y}) {
    *v = getVector<double>(in);
  }
  n.small_drift_at_large_build = in.get<double>();
  n.stats.small_builds = in.get<std::int64_t>();
  n.stats.large_builds = in.get<std::int64_t>();
  n.carried_drift = in.get<double>();
  n.stats.partial_builds = in.get<std::int64_t>();
  return s;
}

}  // namespace crater
