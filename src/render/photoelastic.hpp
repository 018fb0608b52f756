// Synthetic photoelasticity: the light a circular polariscope (dark field) would show through
// each disk, from the disk's contact forces.
//
// A birefringent disk of thickness t seen between crossed circular polarisers transmits
//     I / I0 = sin^2(pi * N),   N = t * (sigma1 - sigma2) / f_sigma,
// where sigma1 - sigma2 is the local principal stress difference and f_sigma [N/m] the
// material's fringe value. The stress inside the disk is estimated, as photoelastic force
// inversion does (Kollmer & Daniels 2019, "PeGS"), by superposing for each contact k the
// Flamant solution of a point load F_k pushing inward at the contact point c_k:
//     t * sigma = sum_k -(2 F_k / pi) * (cos(theta_k) / r_k) * u_k u_k^T  (+ isotropic terms),
// with r_k = |x - c_k|, u_k = (x - c_k) / r_k and theta_k the angle between u_k and the load.
// Isotropic terms (the uniform tension of a loaded disk) do not change sigma1 - sigma2, and the
// thickness cancels, so only F_k, the contact positions and f_sigma enter. For a disk of
// radius R loaded diametrically by F the centre has N = 4 F / (pi R f_sigma). Fringes crowd
// near each contact and a force chain lights up, as in the experiments; it is a picture of
// the model's forces, not a stress computation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/snapshot.hpp"

namespace crater {

/// One load on a disk: the unit vector from the centre to the contact point and |F_n|.
struct ContactLoad {
  float dir_x = 0.0f, dir_y = 0.0f;  ///< [-]
  float force = 0.0f;                ///< [N]
  float unused = 0.0f;               ///< pads to a vec4 for the shader storage buffer
};

/// Every body's loads, gathered from the snapshot's contacts (wall contacts included).
struct DiskLoads {
  std::vector<ContactLoad> loads;     ///< grouped by body
  std::vector<std::int32_t> first;    ///< per body: index of its first load
  std::vector<std::int32_t> count;    ///< per body: how many
};

DiskLoads gatherDiskLoads(const Snapshot& snapshot);

/// The default f_sigma [N/m]: a disk of the mean grain radius loaded diametrically by the
/// 95th percentile contact normal force shows one fringe (N = 1) at its centre.
double automaticFringeValue(const Snapshot& snapshot);

/// Fringe order N at the point (px, py) of a disk, in units of its radius R [m] from its
/// centre; the reference for photoelastic.frag, which computes the same sum.
double fringeOrder(const ContactLoad* loads, int count, double px, double py, double radius,
                   double fringe_value);

/// I / I0 = sin^2(pi N).
double photoelasticIntensity(double fringe_order);

/// How many grains have their fringes closer than two pixels: the fringe order at the
/// centre, N_c, above half the radius in pixels, R ppm / 2 (fewer than 2 px a fringe along a
/// radius, on average). Their fringe order cannot be counted from the picture, which shows
/// them at the mean light, 1/2, where the fringes get that dense (photoelastic.frag).
int unresolvedFringeDisks(const Snapshot& snapshot, double fringe_value, double pixels_per_metre);

/// The colour bar's title: "photoelastic I/I0 [-], f = 120 N/m", and where some grains'
/// fringes are not resolved, "; N unresolved in 37 disks".
std::string photoelasticLabel(const Snapshot& snapshot, double fringe_value,
                              double pixels_per_metre);

}  // namespace crater
