// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Edit distance and suggestions (suggest.h). The distance is the textbook
// two-row dynamic programme; the words are scenario keys, so O(n m) is nothing
// once words longer than kMaxSuggestLength are left out.
#include "scenario/suggest.h"

#include <algorithm>
#include <numeric>

namespace debond {

int editDistance(std::string_view a, std::string_view b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  std::iota(prev.begin(), prev.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int substitution = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, substitution});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  constexpr int kMaxEdits = 3;
  std::string best;
  int bestDistance = kMaxEdits + 1;
  if (word.size() > kMaxSuggestLength) return best;
  for (const std::string& c : candidates) {
    const std::size_t gap =
        c.size() > word.size() ? c.size() - word.size() : word.size() - c.size();
    if (c.size() > kMaxSuggestLength || gap > static_cast<std::size_t>(kMaxEdits)) continue;
    const int d = editDistance(word, c);
    if (d < bestDistance && d < static_cast<int>(word.size())) {
      best = c;
      bestDistance = d;
    }
  }
  return best;
}

std::string shown(std::string_view word) {
  if (word.size() <= kMaxSuggestLength) return std::string(word);
  return std::string(word.substr(0, kMaxSuggestLength - 16)) + "... (" +
         std::to_string(word.size()) + " characters)";
}

std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string best = closestMatch(word, candidates);
  return best.empty() ? std::string() : "; did you mean '" + best + "'?";
}

}  // namespace debond
