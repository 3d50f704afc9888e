// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// "Did you mean ...?" for scenario keys and names: the Levenshtein edit
// distance and the closest of a list of candidates, accepted only within
// three edits (and fewer edits than the word has letters, so that "x" does
// not suggest "y"). Words longer than kMaxSuggestLength are never compared
// (the distance costs the product of the lengths), and `shown` cuts a long
// word down for messages.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace debond {

/// Longest word (bytes) that is compared for a suggestion or echoed whole.
inline constexpr std::size_t kMaxSuggestLength = 64;

/// `word` as a message shows it: whole up to kMaxSuggestLength bytes, else its
/// start and its length ("aaaa... (1048576 characters)").
std::string shown(std::string_view word);

/// Levenshtein distance (insertions, deletions, substitutions; bytes).
int editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word` within 3 edits, or "" when none is (or
/// when `word` is longer than kMaxSuggestLength). Ties go to the earlier candidate.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

/// "; did you mean 'x'?" for the closest candidate, or "" when none is close.
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace debond
