#include "hycar/config/nearest_name.h"

#include <algorithm>
#include <cctype>
#include <utility>

namespace hycar::config {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string nearest_name(const std::string& name, const std::vector<std::string>& candidates) {
  const std::string key = lower(name);
  std::string best;
  // (distance with the containment shortcut, plain edit distance): when a short key contained
  // in the typo ties with a one-letter slip of a longer key, the plain distance picks the slip.
  std::pair<std::size_t, std::size_t> best_distance{std::max<std::size_t>(2, key.size() / 2) + 1,
                                                    0};
  for (const auto& c : candidates) {
    const std::string lc = lower(c);
    const std::size_t raw = edit_distance(key, lc);
    std::size_t d = raw;
    const bool contains = lc.find(key) != std::string::npos || key.find(lc) != std::string::npos;
    if (key.size() >= 3 && lc.size() >= 3 && contains)
      d = std::min<std::size_t>(d, 1);
    if (d < best_distance.first ||
        (d == best_distance.first && !best.empty() && raw < best_distance.second)) {
      best_distance = {d, raw};
      best = c;
    }
  }
  return best;
}

}  // namespace hycar::config
