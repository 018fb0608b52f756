// The structure of a prepared bed, measured in its bulk: packing fraction, coordination
// and rattlers, hexatic order, and the roughness of the surface under the impact point.
//
// The bulk window stays kBulkMargin mean grain diameters away from the side walls, the
// floor and the free surface (less in beds too small for it: bulkWindow), where the walls order a mono bed into layers and the surface
// leaves grains with few contacts. "Bulk grains" are those whose centres lie in the window.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "analysis/contact_network.hpp"
#include "analysis/disk_set.hpp"
#include "analysis/radical_tessellation.hpp"

namespace crater {

inline constexpr double kBulkMargin = 5.0;         ///< bulk window margin [mean diameters]
inline constexpr double kCrystallineOrder = 0.7;   ///< crystalline: |psi6_bar| above this [-]
/// The neighbour rule of psi_6 (bond_order.hpp): radical-plane tessellation, edge-weighted.
inline constexpr const char* kNeighbourRule = "radical-voronoi";

/// Where a bed lies and where it is struck.
struct BedSite {
  BoxWalls walls;                 ///< the box's walls (width [m])
  double surface_y = 0.0;         ///< the free surface across the box [m]
  double impact_x = 0.0;          ///< the roughness window's centre [m]
  double roughness_half_width = 0.0;  ///< the roughness window's half width [m]
};

struct BedStructure {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  double packing_fraction = kNone;      ///< disk area clipped to the bulk window / its area [-]
  double coordination = kNone;          ///< mean contacts of bulk non-rattlers (grains and walls) [-]
  double rattler_fraction = kNone;      ///< bulk rattlers / bulk grains [-]
  double psi6 = kNone;                  ///< |mean psi_6(j)| over bulk grains [-]
  double crystalline_fraction = kNone;  ///< bulk grains with |psi6_bar(j)| > kCrystallineOrder [-]
  double surface_roughness = kNone;     ///< rms of the column tops about their mean [m]
  std::string neighbour_rule = kNeighbourRule;
  std::int64_t bulk_grains = 0;
  Window bulk;                          ///< the bulk window [m]
};

/// Global |psi_6| (|mean psi_6(j)|) and the crystalline fraction (|psi6_bar(j)| >
/// kCrystallineOrder, bond_order.hpp) of the listed grains over the given neighbours.
struct BondOrderFigures {
  double psi6 = BedStructure::kNone;
  double crystalline_fraction = BedStructure::kNone;
};
BondOrderFigures bondOrder(const DiskSet& disks, const std::vector<std::vector<CellNeighbour>>& neighbours,
                           const std::vector<std::uint32_t>& grains);

/// The area of the disk (x, y, r) inside the window [m^2], exact (integrated chord by chord
/// in closed form).
double diskAreaInWindow(double x, double y, double r, const Window& window);

/// Sum of the disks' areas clipped to the window over the window's area [-]; NaN when empty.
double packingFraction(const DiskSet& disks, const Window& window);

/// The bulk window of a bed in `site`: [m, width - m] x [m, surface_y - m], m = kBulkMargin
/// mean diameters, or a quarter of the width or of surface_y where that is less (test beds a
/// few grains deep).
Window bulkWindow(const DiskSet& disks, const BedSite& site);

/// Every figure of the bed's structure; NaN figures where the bulk holds no grain.
BedStructure measureBedStructure(const DiskSet& disks, const BedSite& site);

}  // namespace crater
