#pragma once
#include <optional>
#include <string>
#include <vector>

namespace quicksand {

/// Damerau-Levenshtein distance between `a` and `b` in its optimal-string-alignment form: the
/// fewest insertions, deletions, substitutions and swaps of two adjacent characters that turn
/// `a` into `b` (each counts 1; no substring is edited twice). Case-sensitive.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// Whether `candidate` is close enough to `word` to be its likely misspelling. Both are compared
/// in lower case; with d their edit_distance, it is when d <= max(1, |word| / 3) (integer
/// division) and d < the length of the shorter of the two. So "rong" (4 letters, 1 edit
/// allowed) matches neither "none" nor "ramp" (2 and 3 edits), "hertz_mindlen" matches
/// "hertz_mindlin", "Lattice" matches "lattice" (0 edits once folded).
bool is_likely_misspelling(const std::string& word, const std::string& candidate);

/// The candidate closest to `word` (the first of equally close ones) among those that are its
/// likely misspelling (is_likely_misspelling), or nothing when none is.
std::optional<std::string> did_you_mean(const std::string& word,
                                        const std::vector<std::string>& candidates);

}  // namespace quicksand
