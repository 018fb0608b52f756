// The contact constants of each pair of materials, for a scene with two or more materials
// (scene key `materials:`). Each body carries a material index (Particles::material); a
// pair of bodies of materials a and b takes entry c = a n + b of this table (n materials,
// the table symmetric). With one material there is no table at all: the ContactLaw is every
// pair's, and the pair loop is the one it was before materials existed.
//
// Per pair the table holds what differs between pairs of materials:
//   mu        Coulomb friction [-]
//   zeta      the clipped linear law's damping ratio for the pair's restitution [-]
//   alpha     the Tsuji dashpot's coefficient for it (hertz) [-]
//   hertz_modulus, mindlin   (4/3) E* and 8 G* from the two materials' E, nu [Pa] (hertz)
//   dashpot_scale            what turns a list's unit dashpot (ContactLaw::dashpot with a
//                            table: sqrt(m* k_n), or sqrt(m*) under hertz) into the pair's:
//                            2 zeta (linear), alpha sqrt((4/3) E*) (hertz), 1 (lammps, whose
//                            m* gamma_n is one constant for every pair).
// k_n and k_t of the linear law are pair stiffnesses, not material properties: one for the
// scene (contact.kn, contact.kt_ratio). How a pair's restitution and friction are found (a
// `contacts:` entry, else the mixing rules) is the scene's business (run/material_laws.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/contact_law.hpp"
#include "core/particles.hpp"

namespace crater {

/// The most materials a scene may have (a body's index is one byte; 16 x 16 entries).
constexpr std::size_t kMaxMaterials = 16;

/// One pair of materials' constants.
struct MaterialPair {
  double mu = 0.0;             ///< [-]
  double zeta = 0.0;           ///< [-], linear law
  double alpha = 0.0;          ///< [-], hertz
  double hertz_modulus = 0.0;  ///< (4/3) E* [Pa], hertz
  double mindlin = 0.0;        ///< 8 G* [Pa], hertz
};

struct MaterialTable {
  std::size_t count = 0;  ///< n, the number of materials
  /// n x n entries, [a n + b] for materials a and b, symmetric; struct of arrays, as the
  /// pair loop gathers one field a lane.
  std::vector<double> mu, zeta, alpha, hertz_modulus, mindlin, dashpot_scale;

  std::size_t pairIndex(std::uint8_t a, std::uint8_t b) const { return std::size_t{a} * count + b; }
  MaterialPair pair(std::size_t c) const { return {mu[c], zeta[c], alpha[c], hertz_modulus[c], mindlin[c]}; }
};

/// The table of `count` materials whose pair (a, b) has constants pairs[a count + b]
/// (symmetric; the caller fills both halves); `base` gives the model (linear, hertz,
/// lammps) for the dashpot scales.
std::shared_ptr<const MaterialTable> makeMaterialTable(const ContactLaw& base, std::size_t count,
                                                       const std::vector<MaterialPair>& pairs);

/// `base` with the table: its mu, zeta, alpha and moduli the largest of the pairs', so that
/// the time step (taken from the law's scalars) is that of the stiffest and most damped pair
/// and the friction instance is chosen where any pair has friction.
ContactLaw lawWithMaterials(const ContactLaw& base, std::shared_ptr<const MaterialTable> table);

/// The single law of materials a and b: `law` with the pair's constants and no table.
ContactLaw pairLaw(const ContactLaw& law, std::uint8_t a, std::uint8_t b);

/// The law of bodies a and b of `p`: `law` itself without a table.
inline ContactLaw lawOfBodies(const ContactLaw& law, const Particles& p, std::uint32_t a, std::uint32_t b) {
  return law.materials ? pairLaw(law, p.material[a], p.material[b]) : law;
}

/// The dashpot [kg/s] of bodies a and b from their list entry `list_gamma`.
inline double dashpotOfBodies(const ContactLaw& law, const Particles& p, std::uint32_t a, std::uint32_t b,
                              double list_gamma) {
  if (!law.materials) return list_gamma;
  return list_gamma * law.materials->dashpot_scale[law.materials->pairIndex(p.material[a], p.material[b])];
}

}  // namespace crater
