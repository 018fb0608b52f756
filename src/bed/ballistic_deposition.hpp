// Sequential ballistic deposition after Visscher and Bolsterli (Nature 239, 504, 1972):
// the geometric first stage of bed preparation, before the DEM settling.
//
// Disks enter one at a time, in the given order, at a uniform random x in [r, width - r],
// into a box with a floor at y = 0 and walls at x = 0 and x = width. Each falls straight
// down until it touches the floor or a disk, then rolls, keeping contact, downhill over
// the disk it touches until it meets a second support (disk, floor or wall). There it
// rests if gravity lies in the cone of the two contact normals (for two supports below its
// centre: their centres straddle its x; the floor alone holds it; a wall and a disk below
// hold it); otherwise it rolls on, about the support the motion keeps, or falls off
// vertically once it reaches the height of its support's centre, and all repeats.
// Contacts are exact circle-circle (and circle-line) tangencies, so no pair overlaps
// beyond rounding.
#pragma once

#include <vector>

#include "bed/random.hpp"

namespace crater {

struct PlacedDisk {
  double x = 0.0;  ///< centre [m]
  double y = 0.0;  ///< centre [m], the floor is y = 0
  double r = 0.0;  ///< radius [m]
};

/// Deposits disks of the given radii [m], in order, into a box of the given width [m];
/// element i of the result is disk i. Draws exactly one rng.uniform per disk, so a seed
/// fixes the bed. O(1) work per disk for a flat pile (a hierarchical grid, DiskGrid).
/// Throws InputError for a width or radius that is not positive and finite or a disk
/// wider than the box, and NumericalFailure if a disk has not come to rest after a
/// bounded number of rolls and falls (a bug or degenerate geometry, never expected).
std::vector<PlacedDisk> depositBallistic(const std::vector<double>& radii, double width,
                                         Rng& rng);

/// The same with the drop abscissae given, drop_x[i] in [r_i, width - r_i] [m]: for tests
/// and hand-made piles. Throws InputError also when the sizes differ or an x is outside.
std::vector<PlacedDisk> depositBallisticAt(const std::vector<double>& radii,
                                           const std::vector<double>& drop_x, double width);

/// Area fraction of the disks within the band y in [y_bottom, y_top] of the box
/// [0, width]: the exact areas of the disks' slices in the band (circular segments)
/// over width * (y_top - y_bottom). Throws InputError unless y_top > y_bottom, width > 0.
double packingFraction(const std::vector<PlacedDisk>& disks, double width, double y_bottom,
                       double y_top);

/// The same over the band [0, y_top], floor included.
double packingFraction(const std::vector<PlacedDisk>& disks, double width, double y_top);

/// Height of the highest point of any disk, max(y + r) [m]; 0 for no disks.
double pileTop(const std::vector<PlacedDisk>& disks);

}  // namespace crater
