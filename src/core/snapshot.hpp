// A read-only picture of the world at one instant: what the renderer draws, what states/
// stores and what the viewer serves. Built by World::snapshot() or read back from a stored
// state; the renderer never sees the World itself.
#pragma once

#include <cstdint>
#include <vector>

namespace crater {

enum class BodyKind : std::uint8_t { kGrain = 0, kProjectile = 1, kBody = 2 };

/// One contact between two bodies (indices into the snapshot arrays); j < 0 is a wall:
/// -1 left, -2 right, -3 bottom, -4 top.
struct SnapshotContact {
  std::int32_t i = 0;
  std::int32_t j = 0;
  float normal_force = 0.0f;   ///< |F_n| [N]
  float tangential_force = 0.0f;  ///< F_t along the contact tangent [N]
};

struct Snapshot {
  double time = 0.0;                 ///< simulated time [s]
  double box_width = 0.0;            ///< [m]; 0 when there is no domain
  double box_height = 0.0;           ///< [m]
  bool wall_left = false, wall_right = false, wall_bottom = false, wall_top = false;
  double thickness = 0.0;            ///< disk thickness [m], for stresses
  double kn = 0.0;                   ///< contact normal stiffness [N/m], for stresses
  std::vector<std::uint32_t> id;     ///< stable body id (order of creation)
  std::vector<BodyKind> kind;
  std::vector<double> x, y;          ///< centre [m]
  std::vector<float> vx, vy;         ///< velocity [m/s]
  std::vector<float> omega;          ///< angular velocity [rad/s], counter-clockwise
  std::vector<float> angle;          ///< rotation angle since start [rad]
  std::vector<float> radius;         ///< [m]
  /// Sum over a body's contacts of the normal force magnitudes [N] (the "contact force"
  /// colour mode).
  std::vector<float> contact_force;
  std::vector<SnapshotContact> contacts;  ///< touching pairs and wall contacts

  std::size_t size() const { return x.size(); }
};

}  // namespace crater
