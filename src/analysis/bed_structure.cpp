#include "analysis/bed_structure.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "analysis/bond_order.hpp"
#include "analysis/free_surface.hpp"

namespace crater {
namespace {

// Antiderivative of the half chord h(u) = sqrt(r^2 - u^2): (u h + r^2 asin(u / r)) / 2.
double halfChordIntegral(double u, double r) {
  const double s = std::clamp(u / r, -1.0, 1.0);
  return 0.5 * (u * std::sqrt(std::max(0.0, r * r - u * u)) + r * r * std::asin(s));
}

}  // namespace

double diskAreaInWindow(double x, double y, double r, const Window& w) {
  if (w.empty() || !(r > 0.0)) return 0.0;
  // area = integral over u = x' - x of max(0, min(y + h, y1) - max(y - h, y0)). The
  // integrand changes form where h(u) = |y1 - y| or |y0 - y|; between those points each
  // end is either the arc or the window's edge, and the integral is in closed form.
  const double lo = std::max(w.x0 - x, -r), hi = std::min(w.x1 - x, r);
  if (!(hi > lo)) return 0.0;
  std::vector<double> cuts{lo, hi};
  for (double dy : {w.y1 - y, w.y0 - y}) {
    if (std::abs(dy) < r) {
      const double u = std::sqrt(r * r - dy * dy);
      for (double c : {-u, u}) {
        if (c > lo && c < hi) cuts.push_back(c);
      }
    }
  }
  std::sort(cuts.begin(), cuts.end());
  double area = 0.0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = cuts[k], b = cuts[k + 1];
    if (!(b > a)) continue;
    const double mid = 0.5 * (a + b), h = std::sqrt(std::max(0.0, r * r - mid * mid));
    const bool arc_top = y + h < w.y1, arc_bottom = y - h > w.y0;
    if (std::min(y + h, w.y1) <= std::max(y - h, w.y0)) continue;  // the chord misses the window here
    const double arc = halfChordIntegral(b, r) - halfChordIntegral(a, r);
    const double top = arc_top ? y * (b - a) + arc : w.y1 * (b - a);
    const double bottom = arc_bottom ? y * (b - a) - arc : w.y0 * (b - a);
    area += top - bottom;
  }
  return area;
}

double packingFraction(const DiskSet& disks, const Window& window) {
  if (window.empty()) return BedStructure::kNone;
  double area = 0.0;
  for (std::size_t k = 0; k < disks.size(); ++k) area += diskAreaInWindow(disks.x[k], disks.y[k], disks.r[k], window);
  return area / window.area();
}

Window bulkWindow(const DiskSet& disks, const BedSite& site) {
  double mean_d = 0.0;
  for (double r : disks.r) mean_d += 2.0 * r;
  mean_d /= static_cast<double>(std::max<std::size_t>(1, disks.size()));
  // A bed too small for the full margin keeps a quarter of its width and height each side.
  const double m = std::min({kBulkMargin * mean_d, 0.25 * site.walls.width, 0.25 * site.surface_y});
  return {m, site.walls.width - m, m, site.surface_y - m};
}

BondOrderFigures bondOrder(const DiskSet& disks, const std::vector<std::vector<CellNeighbour>>& neighbours,
                           const std::vector<std::uint32_t>& grains) {
  if (grains.empty()) return {};
  const std::vector<std::complex<double>> psi = localPsi6(disks, neighbours);
  const std::vector<double> order = shellAveragedOrder(psi, neighbours);
  std::complex<double> sum{0.0, 0.0};
  std::size_t crystalline = 0;
  for (std::uint32_t j : grains) {
    sum += psi[j];
    if (order[j] > kCrystallineOrder) ++crystalline;
  }
  const auto n = static_cast<double>(grains.size());
  return {std::abs(sum) / n, static_cast<double>(crystalline) / n};
}

BedStructure measureBedStructure(const DiskSet& disks, const BedSite& site) {
  BedStructure s;
  s.bulk = bulkWindow(disks, site);
  s.surface_roughness = surfaceRoughness(disks.x, disks.y, disks.r, site.impact_x, site.roughness_half_width);
  if (s.bulk.empty()) return s;
  const RadicalTessellation cells = radicalTessellation(disks);
  std::vector<std::uint32_t> bulk;
  for (std::size_t k = 0; k < disks.size(); ++k) {
    if (s.bulk.holds(disks.x[k], disks.y[k]) && cells.bounded[k]) bulk.push_back(static_cast<std::uint32_t>(k));
  }
  s.bulk_grains = static_cast<std::int64_t>(bulk.size());
  if (bulk.empty()) return s;
  s.packing_fraction = packingFraction(disks, s.bulk);
  const ContactNetwork net = contactNetwork(disks, site.walls);
  std::size_t rattlers = 0, contacts = 0;
  for (std::uint32_t j : bulk) {
    if (net.rattler[j]) ++rattlers;
    contacts += static_cast<std::size_t>(net.load_bearing_contacts[j]);
  }
  const auto n = static_cast<double>(bulk.size());
  s.rattler_fraction = static_cast<double>(rattlers) / n;
  s.coordination = rattlers < bulk.size() ? static_cast<double>(contacts) / (n - static_cast<double>(rattlers))
                                          : BedStructure::kNone;
  const BondOrderFigures order = bondOrder(disks, cells.neighbours, bulk);
  s.psi6 = order.psi6;
  s.crystalline_fraction = order.crystalline_fraction;
  return s;
}

}  // namespace crater
