// "Did you mean ...?" for misspelt keys and enum values.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crater {

/// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of
/// two neighbouring characters each cost 1 ("contct" -> "contact" is 1, "radisu" -> "radius" 1).
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `given`, if close enough to be a likely typo: within about a
/// third of its length in edits (case ignored), or the only candidate that `given` begins.
std::optional<std::string> closestMatch(std::string_view given,
                                        const std::vector<std::string_view>& candidates);

/// "a, b, c": the allowed values for a message.
std::string joinNames(const std::vector<std::string_view>& names,
                      std::string_view separator = ", ");

}  // namespace crater
