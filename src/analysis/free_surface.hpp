// The free-surface height of a bed near a point, robust to a lone grain on top and to
// the wavy surface of a poured bed: the median of column tops.
#pragma once

#include <vector>

namespace crater {

/// Splits [x0 - half_width, x0 + half_width] into floor(2 half_width / d) equal columns
/// (at least one), d the mean diameter of the grains centred in the window (edges
/// included), takes in each column the highest grain top (y + r) of the grains centred in
/// it, and returns the median of the tops of the columns that hold a grain [m]; for an
/// even count, the upper of the two middle tops. Returns NaN when no grain lies in the
/// window.
double freeSurfaceHeight(const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<double>& r, double x0, double half_width);

/// The column tops freeSurfaceHeight takes the median of, left to right, empty columns
/// left out [m]; empty when no grain lies in the window.
std::vector<double> columnTops(const std::vector<double>& x, const std::vector<double>& y,
                               const std::vector<double>& r, double x0, double half_width);

/// The roughness of the surface over the same window: the rms deviation of the column tops
/// from their mean [m]. NaN when no grain lies in the window.
double surfaceRoughness(const std::vector<double>& x, const std::vector<double>& y,
                        const std::vector<double>& r, double x0, double half_width);

}  // namespace crater
