#include "scene/number_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace crater {

std::string formatNumber(double value) {
  std::array<char, 64> buffer{};
  // to_chars without a precision gives the shortest text that round-trips exactly.
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  std::string text(buffer.data(), result.ptr);
  const auto exponent = text.find('e');
  if (exponent != std::string::npos && text.find('.') == std::string::npos) {
    text.insert(exponent, ".0");
  }
  return text;
}

std::string formatApprox(double value) {
  std::array<char, 64> buffer{};
  const int length = std::snprintf(buffer.data(), buffer.size(), "%.4g", value);
  return std::string(buffer.data(), static_cast<std::size_t>(length));
}

namespace {

bool isYamlInfinity(std::string_view text) {
  return text == ".inf" || text == ".Inf" || text == ".INF";
}

bool isYamlNan(std::string_view text) { return text == ".nan" || text == ".NaN" || text == ".NAN"; }

std::string_view stripPlus(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') {
    text.remove_prefix(1);
  }
  return text;
}

}  // namespace

std::optional<double> parseNumber(std::string_view text) {
  if (isYamlNan(text)) return std::numeric_limits<double>::quiet_NaN();
  if (isYamlInfinity(stripPlus(text))) return std::numeric_limits<double>::infinity();
  if (text.size() > 1 && text.front() == '-' && isYamlInfinity(text.substr(1))) {
    return -std::numeric_limits<double>::infinity();
  }
  text = stripPlus(text);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc{} || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

bool isOutOfDoubleRange(std::string_view text) {
  text = stripPlus(text);
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && result.ec == std::errc::result_out_of_range &&
         result.ptr == text.data() + text.size();
}

std::optional<std::int64_t> parseInteger(std::string_view text) {
  const std::string_view digits = stripPlus(text);
  std::int64_t value = 0;
  const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (!digits.empty() && result.ec == std::errc{} && result.ptr == digits.data() + digits.size()) {
    return value;
  }
  // Integral floats such as 1e5: exact below 2^53, which covers every count a scene needs.
  const auto number = parseNumber(text);
  constexpr double kExactLimit = 9007199254740992.0;  // 2^53
  if (!number || !std::isfinite(*number) || std::trunc(*number) != *number ||
      std::fabs(*number) > kExactLimit) {
    return std::nullopt;
  }
  return static_cast<std::int64_t>(*number);
}

std::optional<std::uint64_t> parseUnsigned(std::string_view text) {
  const std::string_view digits = stripPlus(text);
  std::uint64_t value = 0;
  const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (!digits.empty() && result.ec == std::errc{} && result.ptr == digits.data() + digits.size()) {
    return value;
  }
  const auto integer = parseInteger(text);
  if (!integer || *integer < 0) return std::nullopt;
  return static_cast<std::uint64_t>(*integer);
}

}  // namespace crater
