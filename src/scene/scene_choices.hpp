// The scene settings that are one of a few named choices: an enum each, and one table per
// enum giving each value its name in a scene file. The reader parses a name once (enumChoice
// in enum_choice.hpp, with the table's names as the allowed ones, in this order); the
// writer, the bed cache's key and summary.json write the name back with nameOf(); every
// other consumer compares enums.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace crater {

/// contact.model: the normal law of every contact.
enum class ContactModelKind {
  kLinear,  ///< F_n = k_n delta, constant k_t (seed eqs. 1-3)
  kHertz,   ///< F_n = (4/3) E* sqrt(R*) delta^(3/2), Mindlin k_t (core/hertz_model.hpp)
};

/// contact.friction_cap: what caps |F_t| <= mu F_cap.
enum class FrictionCapKind {
  kElastic,  ///< F_cap = k_n delta (seed eq. 3)
  kTotal,    ///< F_cap = the whole damped, clipped normal force, as LAMMPS does
};

/// contact.damping: which dashpot, and with it which step semantics.
enum class DampingKind {
  kRestitution,  ///< gamma = 2 zeta(e) sqrt(m* k_n), clipped model; F_n >= 0
  kLammps,       ///< gran/hooke/history: m* gamma_n, F_n may attract; half-step dashpot
};

/// bed.size.kind: the grain diameter distribution.
enum class SizeKind { kMono, kUniform, kDiscrete, kNormal };

/// bed.preparation: how the bed is made.
enum class PreparationKind {
  kBallistic,  ///< sequential deposition to a two-point rest, then DEM settling
};

/// projectile.rotation and bodies[i].rotation.
enum class RotationKind {
  kFree,    ///< integrates its torque
  kLocked,  ///< never rotates
  kDriven,  ///< keeps its initial omega whatever the torque
};

/// time.integrator.
enum class IntegratorKind { kVelocityVerlet, kSymplecticEuler };

template <class E>
struct ChoiceName {
  E value;
  std::string_view name;
};

/// ChoiceNames<E>::kNames: every value of E with its scene-file name.
template <class E>
struct ChoiceNames;

template <>
struct ChoiceNames<ContactModelKind> {
  static constexpr std::array<ChoiceName<ContactModelKind>, 2> kNames{
      {{ContactModelKind::kLinear, "linear"}, {ContactModelKind::kHertz, "hertz"}}};
};

template <>
struct ChoiceNames<FrictionCapKind> {
  static constexpr std::array<ChoiceName<FrictionCapKind>, 2> kNames{
      {{FrictionCapKind::kElastic, "elastic"}, {FrictionCapKind::kTotal, "total"}}};
};

template <>
struct ChoiceNames<DampingKind> {
  static constexpr std::array<ChoiceName<DampingKind>, 2> kNames{
      {{DampingKind::kRestitution, "restitution"}, {DampingKind::kLammps, "lammps"}}};
};

template <>
struct ChoiceNames<SizeKind> {
  static constexpr std::array<ChoiceName<SizeKind>, 4> kNames{{{SizeKind::kMono, "mono"},
                                                               {SizeKind::kUniform, "uniform"},
                                                               {SizeKind::kDiscrete, "discrete"},
                                                               {SizeKind::kNormal, "normal"}}};
};

template <>
struct ChoiceNames<PreparationKind> {
  static constexpr std::array<ChoiceName<PreparationKind>, 1> kNames{
      {{PreparationKind::kBallistic, "ballistic"}}};
};

template <>
struct ChoiceNames<RotationKind> {
  static constexpr std::array<ChoiceName<RotationKind>, 3> kNames{
      {{RotationKind::kFree, "free"}, {RotationKind::kLocked, "locked"}, {RotationKind::kDriven, "driven"}}};
};

template <>
struct ChoiceNames<IntegratorKind> {
  static constexpr std::array<ChoiceName<IntegratorKind>, 2> kNames{
      {{IntegratorKind::kVelocityVerlet, "velocity_verlet"},
       {IntegratorKind::kSymplecticEuler, "symplectic_euler"}}};
};

/// The scene-file name of a choice.
template <class E>
constexpr std::string_view nameOf(E value) {
  for (const ChoiceName<E>& c : ChoiceNames<E>::kNames) {
    if (c.value == value) return c.name;
  }
  return "?";
}

/// The choice a scene-file name stands for; nothing if it names none.
template <class E>
constexpr std::optional<E> choiceNamed(std::string_view name) {
  for (const ChoiceName<E>& c : ChoiceNames<E>::kNames) {
    if (c.name == name) return c.value;
  }
  return std::nullopt;
}

}  // namespace crater
