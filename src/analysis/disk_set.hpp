// A set of disks as the structure measures read it: centres and radii in three arrays,
// and an axis-aligned rectangle (the bulk window a measure is taken over).
#pragma once

#include <cstddef>
#include <vector>

namespace crater {

struct DiskSet {
  std::vector<double> x, y, r;  ///< centres and radii [m]

  std::size_t size() const { return x.size(); }
  void add(double xi, double yi, double ri) {
    x.push_back(xi);
    y.push_back(yi);
    r.push_back(ri);
  }
};

/// The rectangle [x0, x1] x [y0, y1] [m].
struct Window {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;

  bool empty() const { return !(x1 > x0 && y1 > y0); }
  double area() const { return empty() ? 0.0 : (x1 - x0) * (y1 - y0); }
  bool holds(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

}  // namespace crater
