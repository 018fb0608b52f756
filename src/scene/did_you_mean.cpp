#include "scene/did_you_mean.hpp"

#include <algorithm>
#include <cctype>

namespace crater {

std::size_t editDistance(std::string_view a, std::string_view b) {
  // Three rolling rows of the dynamic programme: d[i][j] = distance of a[0,i) and b[0,j).
  const std::size_t m = b.size();
  std::vector<std::size_t> before(m + 1), previous(m + 1), current(m + 1);
  for (std::size_t j = 0; j <= m; ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    before.swap(previous);
    previous.swap(current);
  }
  return previous[m];
}

namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::optional<std::string> closestMatch(std::string_view given,
                                        const std::vector<std::string_view>& candidates) {
  const std::string key = lower(given);
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const std::string_view candidate : candidates) {
    const std::size_t distance = editDistance(key, lower(candidate));
    if (!best || distance < best_distance) {
      best = std::string(candidate);
      best_distance = distance;
    }
  }
  const std::size_t limit = std::max<std::size_t>(1, std::min<std::size_t>(3, key.size() / 3));
  if (best && best_distance <= limit) return best;
  // An abbreviation ("dt_frac") is worth suggesting when it names one key only.
  std::optional<std::string> prefix_match;
  for (const std::string_view candidate : candidates) {
    if (key.size() >= 3 && lower(candidate).starts_with(key)) {
      if (prefix_match) return std::nullopt;
      prefix_match = std::string(candidate);
    }
  }
  return prefix_match;
}

std::string joinNames(const std::vector<std::string_view>& names, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += separator;
    out += names[i];
  }
  return out;
}

}  // namespace crater
