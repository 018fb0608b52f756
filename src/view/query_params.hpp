// The query parameters of one request, read strictly: a number is a whole decimal number
// with nothing after it, finite, inside the bounds the route allows; anything else is a
// RequestError 400 naming the parameter and what is allowed.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace crater {

class QueryParams {
 public:
  QueryParams() = default;
  explicit QueryParams(std::map<std::string, std::string> values) : values_(std::move(values)) {}

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  /// A copy with `name` set to `value` where it is absent.
  QueryParams withDefault(const std::string& name, const std::string& value) const {
    QueryParams copy = *this;
    copy.values_.emplace(name, value);
    return copy;
  }
  std::optional<std::string> text(const std::string& name) const;

  /// An integer in [low, high]; `fallback` when absent.
  long long integer(const std::string& name, long long low, long long high,
                    std::optional<long long> fallback = std::nullopt) const;
  /// A finite number in [low, high]; `fallback` when absent.
  double number(const std::string& name, double low, double high,
                std::optional<double> fallback = std::nullopt) const;
  /// `count` finite numbers separated by commas ("0.01,0.02,0.05,0.04"); empty when absent.
  std::vector<double> numbers(const std::string& name, std::size_t count) const;
  /// "1", "true", "on" or "0", "false", "off"; `fallback` when absent.
  bool flag(const std::string& name, bool fallback) const;
  /// One of `choices`; `fallback` when absent.
  std::string choice(const std::string& name, const std::vector<std::string>& choices,
                     const std::string& fallback) const;

 private:
  std::map<std::string, std::string> values_;
};

/// The whole text as an integer / finite number, or nullopt (no sign games, no trailing text,
/// no hex, no "nan", no "inf").
std::optional<long long> parseInteger(const std::string& text);
std::optional<double> parseNumber(const std::string& text);

}  // namespace crater
