// The hexatic bond-orientational order of a disk and its neighbours:
//   psi_6(j) = sum_k w_jk exp(6 i theta_jk) / sum_k w_jk,
// theta_jk the angle of the bond from j to neighbour k. |psi_6(j)| = 1 for a disk at the
// centre of a regular hexagon of neighbours; a disk in a square lattice gives 0.
//
// Which disks count as neighbours decides whether random packings read as ordered. With
// contacts only (w = 1), a disk with three contacts at random angles has |psi_6| > 0.7
// about a quarter of the time. The rule used for beds is the radical-plane (power)
// tessellation with each neighbour weighted by the length of the cell edge the two share
// (Mickel et al., J. Chem. Phys. 138, 044501, 2013): a disk has about six neighbours in any
// dense packing, and a degenerate edge (four co-circular centres, as in a square lattice)
// weighs nothing, so the measure is continuous in the positions.
//
// Even so, the local |psi_6(j)| of a disordered packing is often high: in a ballistic deposit
// of disks uniform in [0.8 d, 1.2 d], a fifth of the disks have |psi_6(j)| > 0.7 (contacts
// only: about the same). What sets a crystal apart is that neighbouring disks share the
// phase of psi_6. The order that decides "crystalline" is therefore averaged over the disk
// and its first shell (after Lechner and Dellago, J. Chem. Phys. 129, 114707, 2008):
//   psi6_bar(j) = (P_j / 6 psi_6(j) + sum_k l_jk psi_6(k)) / (7 P_j / 6),
// l_jk the shared edge lengths and P_j = sum_k l_jk the cell's perimeter, so that a hexagonal
// cell weighs itself and each of its six neighbours alike. In the same deposit 1 % of the
// disks have |psi6_bar| > 0.7; in a perfect triangular lattice every one (|psi6_bar| = 1).
#pragma once

#include <complex>
#include <vector>

#include "analysis/disk_set.hpp"
#include "analysis/radical_tessellation.hpp"

namespace crater {

/// psi_6 of disk j over the given neighbours, weighted by their edge_length; 0 when the
/// weights sum to 0 (no neighbours).
std::complex<double> localPsi6(const DiskSet& disks, std::size_t j,
                               const std::vector<CellNeighbour>& neighbours);

/// psi_6(j) of every disk over its neighbours.
std::vector<std::complex<double>> localPsi6(const DiskSet& disks,
                                            const std::vector<std::vector<CellNeighbour>>& neighbours);

/// |psi6_bar(j)| of every disk: psi_6 averaged over the disk and its neighbours, as above.
std::vector<double> shellAveragedOrder(const std::vector<std::complex<double>>& psi6,
                                       const std::vector<std::vector<CellNeighbour>>& neighbours);

/// |psi6_bar(j)| of every disk over its radical-tessellation neighbours (the order that
/// rates a disk crystalline). A disk with an unbounded cell (on the convex hull) is measured
/// over its finite edges only.
std::vector<double> localOrder(const DiskSet& disks);

/// The same neighbour lists with every weight set to 1 (each neighbour counts once).
std::vector<std::vector<CellNeighbour>> unweighted(std::vector<std::vector<CellNeighbour>> neighbours);

}  // namespace crater
