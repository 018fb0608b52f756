// Body storage as a structure of arrays: the force loops stream through x, y, vx, ... and
// touch only what they use. Index order may be changed by spatial sorting; `id` stays with
// the body.
#pragma once

#include <cstdint>
#include <vector>

#include "core/aligned_vector.hpp"
#include "core/snapshot.hpp"

namespace crater {

enum class RotationMode : std::uint8_t {
  kFree = 0,    ///< integrates its torque
  kLocked = 1,  ///< never rotates
  kDriven = 2,  ///< keeps its initial omega whatever the torque
};

/// Everything needed to add one body.
struct BodySpec {
  double x = 0.0, y = 0.0;      ///< centre [m]
  double vx = 0.0, vy = 0.0;    ///< [m/s]
  double omega = 0.0;           ///< [rad/s]
  double radius = 1e-3;         ///< [m]
  double density = 2500.0;      ///< [kg/m^3]
  BodyKind kind = BodyKind::kGrain;
  RotationMode rotation = RotationMode::kFree;
  bool fixed = false;           ///< moves at constant velocity, feels no force or gravity
  /// Index of its material in the world's MaterialTable (core/material_table.hpp); 0 where
  /// the scene has one material or none.
  std::uint8_t material = 0;
};

/// What a body's contacts add up to in a step, side by side: a pair adds its contribution
/// to a body with one 32-byte read, add and write (pair_scatter.hpp), not four scalar ones
/// in four arrays.
struct alignas(32) ContactSums {
  double fx = 0.0, fy = 0.0;      ///< contact force [N]
  double torque = 0.0;            ///< contact torque [N m]
  double contact_force = 0.0;     ///< sum of |F_n| over contacts, for rendering [N]
  bool operator==(const ContactSums&) const = default;
};
static_assert(sizeof(ContactSums) == 32, "one AVX register");

struct Particles {
  std::vector<std::uint32_t> id;
  std::vector<BodyKind> kind;
  std::vector<RotationMode> rotation;
  AlignedVector<double> x, y;           ///< centre [m]
  AlignedVector<double> vx, vy;         ///< velocity [m/s] (half-step in velocity Verlet)
  /// Velocity predicted at the force evaluation time, v(t) + dt a(t) in velocity Verlet:
  /// the dashpot must see the velocity at the same instant as the positions, or it lags
  /// by half a step and the restitution error becomes first order in dt [m/s]. Kept as the
  /// latest forces used it until the next step predicts it again (snapshots read it).
  AlignedVector<double> vx_pred, vy_pred;
  AlignedVector<double> omega;          ///< angular velocity [rad/s]
  AlignedVector<double> angle;          ///< rotation since start [rad]
  AlignedVector<ContactSums> sums;      ///< contact force, torque and |F_n| sum
  AlignedVector<double> radius;         ///< [m]
  AlignedVector<double> mass;           ///< m = rho pi r^2 t [kg]
  AlignedVector<double> inv_mass;       ///< 1/m, 0 for fixed bodies [1/kg]
  AlignedVector<double> inv_inertia;    ///< 1/I, I = m r^2 / 2; 0 unless rotation is free [1/(kg m^2)]
  AlignedVector<double> gravity_scale;  ///< 1 for mobile bodies, 0 for fixed ones [-]
  std::vector<std::uint8_t> material;   ///< material index (BodySpec::material)

  std::size_t size() const { return x.size(); }

  /// Appends a body; thickness [m] gives the mass of the disk.
  std::uint32_t add(const BodySpec& spec, double thickness);

  /// Reorders every array so that new index k holds old index order[k].
  void permute(const std::vector<std::uint32_t>& order);
  /// One field of every body's sums, as an array (the state files keep them as arrays).
  std::vector<double> sumColumn(double ContactSums::*field) const;
  void setSumColumn(double ContactSums::*field, const std::vector<double>& values);
  /// What add() would take to make body k again (its density from m = rho pi r^2 t).
  BodySpec spec(std::size_t k, double thickness) const;
};

}  // namespace crater
