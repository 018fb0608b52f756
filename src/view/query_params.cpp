#include "view/query_params.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "view/request_error.hpp"

namespace crater {
namespace {

std::string shown(const std::string& text) {
  std::string quoted = "'";
  quoted.append(text, 0, 40);
  quoted.append(text.size() > 40 ? "...'" : "'");
  return quoted;
}

std::string formatBound(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

std::optional<long long> parseInteger(const std::string& text) {
  if (text.empty() || text.size() > 20) return std::nullopt;
  long long value = 0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(begin, end, value);
  if (error != std::errc() || stop != end) return std::nullopt;
  return value;
}

std::optional<double> parseNumber(const std::string& text) {
  if (text.empty() || text.size() > 40) return std::nullopt;
  // Decimal digits, one sign, a point and an exponent only: strtod would also take "nan",
  // "inf" and hexadecimal, which no page sends.
  for (const char c : text) {
    const bool allowed = (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' ||
                         c == 'e' || c == 'E';
    if (!allowed) return std::nullopt;
  }
  char* stop = nullptr;
  const double value = std::strtod(text.c_str(), &stop);
  if (stop != text.c_str() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<std::string> QueryParams::text(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

long long QueryParams::integer(const std::string& name, long long low, long long high,
                               std::optional<long long> fallback) const {
  const auto value = text(name);
  if (!value) {
    if (fallback) return *fallback;
    throw RequestError(400, "missing parameter '" + name + "' (an integer " +
                                std::to_string(low) + ".." + std::to_string(high) + ")");
  }
  const auto parsed = parseInteger(*value);
  if (!parsed) {
    throw RequestError(400, "parameter '" + name + "': expected an integer, got " + shown(*value));
  }
  if (*parsed < low || *parsed > high) {
    throw RequestError(400, "parameter '" + name + "' = " + std::to_string(*parsed) +
                                " is out of range " + std::to_string(low) + ".." +
                                std::to_string(high));
  }
  return *parsed;
}

double QueryParams::number(const std::string& name, double low, double high,
                           std::optional<double> fallback) const {
  const auto value = text(name);
  if (!value) {
    if (fallback) return *fallback;
    throw RequestError(400, "missing parameter '" + name + "' (a number)");
  }
  const auto parsed = parseNumber(*value);
  if (!parsed) {
    throw RequestError(400, "parameter '" + name + "': expected a finite number, got " +
                                shown(*value));
  }
  if (*parsed < low || *parsed > high) {
    throw RequestError(400, "parameter '" + name + "' = " + *value + " is out of range " +
                                formatBound(low) + ".." + formatBound(high));
  }
  return *parsed;
}

std::vector<double> QueryParams::numbers(const std::string& name, std::size_t count) const {
  const auto value = text(name);
  if (!value) return {};
  std::vector<double> out;
  std::size_t begin = 0;
  while (begin <= value->size()) {
    const std::size_t end = std::min(value->find(',', begin), value->size());
    const auto parsed = parseNumber(value->substr(begin, end - begin));
    if (!parsed || out.size() == count) {
      throw RequestError(400, "parameter '" + name + "': expected " + std::to_string(count) +
                                  " finite numbers separated by commas, got " + shown(*value));
    }
    out.push_back(*parsed);
    begin = end + 1;
  }
  if (out.size() != count) {
    throw RequestError(400, "parameter '" + name + "': expected " + std::to_string(count) +
                                " numbers separated by commas, got " + shown(*value));
  }
  return out;
}

bool QueryParams::flag(const std::string& name, bool fallback) const {
  const auto value = text(name);
  if (!value) return fallback;
  if (*value == "1" || *value == "true" || *value == "on") return true;
  if (*value == "0" || *value == "false" || *value == "off") return false;
  throw RequestError(400, "parameter '" + name + "': expected 1 or 0, got " + shown(*value));
}

std::string QueryParams::choice(const std::string& name, const std::vector<std::string>& choices,
                                const std::string& fallback) const {
  const auto value = text(name);
  if (!value) return fallback;
  for (const std::string& c : choices) {
    if (*value == c) return c;
  }
  std::string allowed;
  for (const std::string& c : choices) allowed += (allowed.empty() ? "" : ", ") + c;
  throw RequestError(400, "parameter '" + name + "': expected one of " + allowed + ", got " +
                              shown(*value));
}

}  // namespace crater
