// SPDX-License-Identifier: Apache-2.0
// "Did you mean": the known name nearest to a misspelt one, by the optimal-string-alignment
// distance (Damerau's edit operations: insert, delete, substitute, swap two neighbours), so
// `slove` finds `solve` and `lakshmann` finds `lakshman`.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace asmplan {

/// The edit distance between two words, case ignored (each swap of neighbours counts 1).
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The candidate nearest to `word` when it is near enough to be what was meant: at most one
/// edit for words of up to four letters, two up to eight, three beyond; or a candidate that
/// begins with the word (`--time` for `--time-limit`) when it is the only one. Ties go to the
/// candidate listed first.
std::optional<std::string> nearest_name(const std::string& word, const std::vector<std::string>& candidates);

/// " (did you mean 'NAME'?)" for the nearest candidate, or "" when none is near.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace asmplan
