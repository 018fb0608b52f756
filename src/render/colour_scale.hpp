// How a value becomes a place on the colour map and on the colour bar: linearly, or on a
// log scale (contact forces spread over decades: roughly exponentially distributed, with the
// force chains carrying several times the mean); and the percentile that sets an automatic
// range's upper end.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace crater {

enum class ColourScale { kLinear, kLog };

/// "linear" or "log"; throws InputError naming the choices.
ColourScale parseColourScale(const std::string& name);

/// The fraction of the colour map for value v in [low, high]:
///   linear: (v - low) / (high - low);
///   log:    ln(v / low) / ln(high / low), and 0 for v <= 0 (log needs 0 < low < high).
/// Outside [0, 1] where v is outside the range (the colour map clamps).
double scaleFraction(ColourScale scale, double v, double low, double high);

/// The colour bar's tick values: round numbers (1, 2 or 5 x 10^k, about four intervals) for
/// linear; for log the powers of ten in the range, with 2 and 5 times them when the range
/// holds fewer than two decades.
std::vector<double> scaleTicks(ColourScale scale, double low, double high);

/// The p-th percentile (0..100) of the values, interpolated between the sorted values as
/// numpy's default does: at position p/100 * (n - 1) of the sorted list. NaN for no values.
double percentile(std::vector<double> values, double p);

/// The percentile of the grains' values an automatic force range ends at [-].
inline constexpr double kForceRangePercentile = 99.0;

/// An automatic log range's lower end, as a fraction of its upper end: three decades [-].
inline constexpr double kLogRangeDecades = 1.0e-3;

}  // namespace crater
