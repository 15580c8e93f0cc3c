#pragma once
#include <optional>
#include <string>
#include <vector>

namespace quicksand {

/// Levenshtein distance between `a` and `b` (insertions, deletions, substitutions).
std::size_t edit_distance(const std::string& a, const std::string& b);
/// The candidate closest to `word`, if it is close enough to be a likely misspelling
/// (distance <= max(2, |word| / 3)).
std::optional<std::string> did_you_mean(const std::string& word,
                                        const std::vector<std::string>& candidates);

}  // namespace quicksand
