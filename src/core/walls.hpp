// Flat walls of the box [0, width] x [0, height]. A body touches wall w when its overlap
// delta = r - (distance from the centre to the wall plane) is positive.
#pragma once

#include <array>

namespace crater {

enum WallSide : int { kWallLeft = 0, kWallRight = 1, kWallBottom = 2, kWallTop = 3 };

struct Walls {
  std::array<bool, 4> present{false, false, false, false};
  double width = 0.0;   ///< [m]
  double height = 0.0;  ///< [m]

  bool any() const { return present[0] || present[1] || present[2] || present[3]; }

  /// Distance [m] from a centre (x, y) to wall w's plane.
  double distance(int w, double x, double y) const {
    switch (w) {
      case kWallLeft: return x;
      case kWallRight: return width - x;
      case kWallBottom: return y;
      default: return height - y;
    }
  }
  /// Unit normal from a body towards wall w.
  static std::array<double, 2> normal(int w) {
    switch (w) {
      case kWallLeft: return {-1.0, 0.0};
      case kWallRight: return {1.0, 0.0};
      case kWallBottom: return {0.0, -1.0};
      default: return {0.0, 1.0};
    }
  }
};

}  // namespace crater
