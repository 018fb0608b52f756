#include "core/material_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crater {

std::shared_ptr<const MaterialTable> makeMaterialTable(const ContactLaw& base, std::size_t count,
                                                       const std::vector<MaterialPair>& pairs) {
  if (count < 2 || count > kMaxMaterials || pairs.size() != count * count) {
    throw std::invalid_argument("makeMaterialTable: 2 to 16 materials and n x n pairs");
  }
  auto table = std::make_shared<MaterialTable>();
  table->count = count;
  for (const MaterialPair& m : pairs) {
    table->mu.push_back(m.mu);
    table->zeta.push_back(m.zeta);
    table->alpha.push_back(m.alpha);
    table->hertz_modulus.push_back(m.hertz_modulus);
    table->mindlin.push_back(m.mindlin);
    // The pair's dashpot over the unit one (ContactLaw::dashpot): 2 zeta sqrt(m* k_n) over
    // sqrt(m* k_n); alpha sqrt(m* (4/3) E*) over sqrt(m*); m* gamma_n over itself.
    table->dashpot_scale.push_back(base.lammps  ? 1.0
                                   : base.hertz ? m.alpha * std::sqrt(m.hertz_modulus)
                                                : 2.0 * m.zeta);
  }
  return table;
}

ContactLaw lawWithMaterials(const ContactLaw& base, std::shared_ptr<const MaterialTable> table) {
  ContactLaw law = base;
  const MaterialTable& t = *table;
  law.mu = *std::max_element(t.mu.begin(), t.mu.end());
  law.zeta = base.lammps ? base.zeta : *std::max_element(t.zeta.begin(), t.zeta.end());
  if (base.hertz) {
    law.alpha = *std::max_element(t.alpha.begin(), t.alpha.end());
    law.hertz_modulus = *std::max_element(t.hertz_modulus.begin(), t.hertz_modulus.end());
    law.mindlin = *std::max_element(t.mindlin.begin(), t.mindlin.end());
  }
  law.materials = std::move(table);
  return law;
}

ContactLaw pairLaw(const ContactLaw& law, std::uint8_t a, std::uint8_t b) {
  ContactLaw out = law;
  out.materials.reset();
  if (!law.materials) return out;
  const MaterialPair m = law.materials->pair(law.materials->pairIndex(a, b));
  out.mu = m.mu;
  if (!law.lammps) out.zeta = m.zeta;
  if (law.hertz) {
    out.alpha = m.alpha;
    out.hertz_modulus = m.hertz_modulus;
    out.mindlin = m.mindlin;
  }
  return out;
}

}  // namespace crater
