// Numbers in text tables and files: printf's %.Ng, N significant digits. The run's tables
// (trajectory.csv, energy.csv, final_state.csv) take kTableDigits; the packing files, which
// another run reads back as its bed, take kExactDigits, enough for any double to read back
// to the same bits.
#pragma once

#include <cstdio>
#include <initializer_list>
#include <string>

namespace crater {

inline constexpr int kExactDigits = 17;  ///< round trip of any double
inline constexpr int kTableDigits = 12;  ///< tables read by people and plots

/// Appends `v` with `digits` significant digits (%.*g: "0.5", "1.25e-07").
inline void appendNumber(std::string& out, double v, int digits) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  out += buffer;
}

/// The numbers separated by `separator`, then a newline.
inline void appendRow(std::string& out, char separator, std::initializer_list<double> values,
                      int digits) {
  bool first = true;
  for (const double v : values) {
    if (!first) out += separator;
    appendNumber(out, v, digits);
    first = false;
  }
  out += '\n';
}

}  // namespace crater
