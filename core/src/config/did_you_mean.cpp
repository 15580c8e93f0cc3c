#include "quicksand/config/did_you_mean.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace quicksand {

namespace {
std::string lower_case(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}
}  // namespace

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // Three rows of the (|a|+1) x (|b|+1) table: two back (for swaps), one back, this one.
  std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), row(b.size() + 1);
  std::iota(previous.begin(), previous.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({previous[j] + 1, row[j - 1] + 1, substitute});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        row[j] = std::min(row[j], before[j - 2] + 1);
    }
    std::swap(before, previous);
    std::swap(previous, row);
  }
  return previous[b.size()];
}

bool is_likely_misspelling(const std::string& word, const std::string& candidate) {
  const std::size_t d = edit_distance(lower_case(word), lower_case(candidate));
  const std::size_t shorter = std::min(word.size(), candidate.size());
  return d <= std::max<std::size_t>(1, word.size() / 3) && d < shorter;
}

std::optional<std::string> did_you_mean(const std::string& word,
                                        const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    if (!is_likely_misspelling(word, c)) continue;
    const auto d = edit_distance(lower_case(word), lower_case(c));
    if (!best || d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace quicksand
