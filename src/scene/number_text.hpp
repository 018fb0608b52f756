// Numbers as scene text: the shortest text that reads back to the same double, and strict
// parsers that say whether the whole text was a number (no trailing junk, no silent rounding).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace crater {

/// Shortest decimal text that parses back to exactly `value` (finite values only). An
/// exponent always comes with a mantissa dot ("1.0e-05", not "1e-05") so that YAML 1.1
/// readers such as PyYAML see a float too, not a string.
std::string formatNumber(double value);

/// A derived quantity for a message, to 4 significant digits ("0.0005", "1.235e-07").
std::string formatApprox(double value);

/// Parses the whole of `text` as a decimal or scientific number; a leading '+' is allowed.
/// YAML's .inf/.nan spellings give inf/nan (the caller rejects them with a clear message).
/// Empty optional when the text is not a number or overflows a double.
std::optional<double> parseNumber(std::string_view text);

/// True when `text` is a number in form but beyond a double's range ("1e400", "1e-400"),
/// so a message can say so instead of "not a number".
bool isOutOfDoubleRange(std::string_view text);

/// Parses the whole of `text` as an integer, also written as an integral float ("1e5",
/// "16000.0"); empty when it is not one or does not fit an int64.
std::optional<std::int64_t> parseInteger(std::string_view text);

/// Same for unsigned 64-bit values (seeds), which a double cannot hold exactly.
std::optional<std::uint64_t> parseUnsigned(std::string_view text);

}  // namespace crater
