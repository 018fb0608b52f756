#include "analysis/bond_order.hpp"

#include <cmath>

namespace crater {

std::complex<double> localPsi6(const DiskSet& disks, std::size_t j,
                               const std::vector<CellNeighbour>& neighbours) {
  std::complex<double> sum{0.0, 0.0};
  double weight = 0.0;
  for (const CellNeighbour& n : neighbours) {
    const double theta = std::atan2(disks.y[n.index] - disks.y[j], disks.x[n.index] - disks.x[j]);
    sum += n.edge_length * std::polar(1.0, 6.0 * theta);
    weight += n.edge_length;
  }
  return weight > 0.0 ? sum / weight : std::complex<double>{0.0, 0.0};
}

std::vector<std::complex<double>> localPsi6(const DiskSet& disks,
                                            const std::vector<std::vector<CellNeighbour>>& neighbours) {
  std::vector<std::complex<double>> psi(disks.size());
  for (std::size_t j = 0; j < disks.size(); ++j) psi[j] = localPsi6(disks, j, neighbours[j]);
  return psi;
}

std::vector<double> shellAveragedOrder(const std::vector<std::complex<double>>& psi6,
                                       const std::vector<std::vector<CellNeighbour>>& neighbours) {
  std::vector<double> order(psi6.size(), 0.0);
  for (std::size_t j = 0; j < psi6.size(); ++j) {
    std::complex<double> shell{0.0, 0.0};
    double perimeter = 0.0;
    for (const CellNeighbour& n : neighbours[j]) {
      shell += n.edge_length * psi6[n.index];
      perimeter += n.edge_length;
    }
    if (perimeter > 0.0) order[j] = std::abs((perimeter / 6.0 * psi6[j] + shell) / (7.0 * perimeter / 6.0));
  }
  return order;
}

std::vector<double> localOrder(const DiskSet& disks) {
  const RadicalTessellation cells = radicalTessellation(disks);
  return shellAveragedOrder(localPsi6(disks, cells.neighbours), cells.neighbours);
}

std::vector<std::vector<CellNeighbour>> unweighted(std::vector<std::vector<CellNeighbour>> neighbours) {
  for (auto& list : neighbours) {
    for (CellNeighbour& n : list) n.edge_length = 1.0;
  }
  return neighbours;
}

}  // namespace crater
