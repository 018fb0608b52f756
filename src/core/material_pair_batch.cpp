// The batched pair loop of a law with a material table (two or more materials, see
// core/material_table.hpp), in a translation unit of its own so that the force loops' units
// hold the single-material instances only and inline them as they would without materials.
//
// The same law (contact_law.hpp) as every other batch: each pair's constants (mu, dashpot
// scale, and under hertz (4/3) E* and 8 G*) are gathered from the table by the pair's
// materials into lanes, and put in that group's LawConstants, whose fields are per lane.
// The bodies come from the record window where it covers the batch, else from arrays, as
// in evaluatePairBatchWith.
#include "core/material_table.hpp"
#include "core/pair_kernel.hpp"

namespace crater {
namespace {

/// The table's constants of pairs [0, count) of a batch, one array a field.
struct PairMaterialLanes {
  alignas(64) double mu[kPairBatch];
  alignas(64) double gamma[kPairBatch];  ///< the list's dashpot times the pair's dashpot_scale [kg/s]
  alignas(64) double hertz_modulus[kPairBatch];
  alignas(64) double mindlin[kPairBatch];
};

void gatherMaterials(const BodyArrays& p, const PairArrays& q, std::size_t count, const MaterialTable& t,
                     bool hertz, PairMaterialLanes& lanes) {
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t c = t.pairIndex(p.material[q.i[k]], p.material[q.j[k]]);
    lanes.mu[k] = t.mu[c];
    lanes.gamma[k] = q.gamma[k] * t.dashpot_scale[c];
    if (hertz) {
      lanes.hertz_modulus[k] = t.hertz_modulus[c];
      lanes.mindlin[k] = t.mindlin[c];
    }
  }
}

/// `base` with the per-pair constants of lanes [k, k + B::kLanes).
template <class B, class Normal>
LawConstants<typename B::V> constantsOfGroup(const LawConstants<typename B::V>& base, const PairMaterialLanes& lanes,
                                             std::size_t k) {
  LawConstants<typename B::V> c = base;
  c.mu = B::load(lanes.mu + k);
  if constexpr (std::is_same_v<Normal, HertzNormal>) {
    c.hertz_modulus = B::load(lanes.hertz_modulus + k);
    c.mindlin = B::load(lanes.mindlin + k);
  }
  return c;
}

template <bool kFriction, class Normal>
std::int64_t materialBatchWith(const BodyArrays& p, const PairArrays& all, std::size_t begin, std::size_t count,
                               const ContactLaw& law, double dt, PairBatch& out) {
  using B = WideBackend;
  constexpr std::size_t kLanes = B::kLanes;
  const PairArrays listed = all.from(begin);
  PairMaterialLanes lanes;
  gatherMaterials(p, listed, count, *law.materials, law.hertz, lanes);
  // The law reads each pair's dashpot from the lanes, its history from the list.
  const PairArrays q(listed.i, listed.j, lanes.gamma, listed.xi, listed.touching);
  std::int64_t contacts = 0;
  std::size_t k = 0;
  if constexpr (B::kRecordGather) {
    // Whole groups from the bodies' records where the window covers the batch, as
    // evaluatePairBatchWith takes them (the same numbers as the arrays' path).
    if (coverBatch(p, q.i, q.j, count)) {
      const LawConstants<typename B::V> base(law, dt, B::mask(true), B::mask(false));
      for (; k + kLanes <= count; k += kLanes) {
        contacts += lawOfGroup<B, kFriction, Normal>(groupFromRecords<B, kFriction>(*p.window, q.i + k, q.j + k),
                                                           q, constantsOfGroup<B, Normal>(base, lanes, k), k, out);
      }
    }
  }
  if (k == count) return contacts;
  PairInputs in;
  gatherPairInputs<kFriction>(p, q.i, q.j, k, count, in);
  if constexpr (kLanes > 1) {
    const LawConstants<typename B::V> base(law, dt, B::mask(true), B::mask(false));
    for (; k + kLanes <= count; k += kLanes) {
      contacts += lawOfGroup<B, kFriction, Normal>(groupFromInputs<B, kFriction>(in, k), q,
                                                         constantsOfGroup<B, Normal>(base, lanes, k), k, out);
    }
  }
  const LawConstants<double> base(law, dt, true, false);
  for (; k < count; ++k) {
    contacts += lawOfGroup<ScalarBackend, kFriction, Normal>(
        groupFromInputs<ScalarBackend, kFriction>(in, k), q, constantsOfGroup<ScalarBackend, Normal>(base, lanes, k),
        k, out);
  }
  return contacts;
}

}  // namespace

template <bool kFriction>
std::int64_t evaluateMaterialPairBatch(const BodyArrays& p, const PairArrays& q, std::size_t begin,
                                       std::size_t count, const ContactLaw& law, double dt, PairBatch& out) {
  if (law.lammps) return materialBatchWith<kFriction, LammpsNormal>(p, q, begin, count, law, dt, out);
  if (law.hertz) return materialBatchWith<kFriction, HertzNormal>(p, q, begin, count, law, dt, out);
  return materialBatchWith<kFriction, LinearNormal>(p, q, begin, count, law, dt, out);
}

template std::int64_t evaluateMaterialPairBatch<true>(const BodyArrays&, const PairArrays&, std::size_t,
                                                      std::size_t, const ContactLaw&, double, PairBatch&);
template std::int64_t evaluateMaterialPairBatch<false>(const BodyArrays&, const PairArrays&, std::size_t,
                                                       std::size_t, const ContactLaw&, double, PairBatch&);

}  // namespace crater
