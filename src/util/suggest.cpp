// SPDX-License-Identifier: Apache-2.0
#include "util/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace asmplan {

namespace {

std::string lower(const std::string& text) {
    std::string out = text;
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

std::size_t allowed_edits(std::size_t length) {
    if (length <= 4) return 1;
    if (length <= 8) return 2;
    return 3;
}

}  // namespace

std::size_t edit_distance(const std::string& a_text, const std::string& b_text) {
    const std::string a = lower(a_text);
    const std::string b = lower(b_text);
    // Three rows of the dynamic programme: the swap looks two rows back.
    std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitution = a[i - 1] == b[j - 1] ? 0 : 1;
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + substitution});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                current[j] = std::min(current[j], before[j - 2] + 1);
        }
        std::swap(before, previous);
        std::swap(previous, current);
    }
    return previous[b.size()];
}

std::optional<std::string> nearest_name(const std::string& word, const std::vector<std::string>& candidates) {
    if (word.empty()) return std::nullopt;
    std::optional<std::string> best;
    std::size_t best_distance = allowed_edits(word.size()) + 1;
    for (const std::string& candidate : candidates) {
        const std::size_t distance = edit_distance(word, candidate);
        if (distance < best_distance) {
            best = candidate;
            best_distance = distance;
        }
    }
    if (best) return best;
    // A word that starts exactly one candidate (at least three letters of it).
    std::optional<std::string> prefixed;
    if (word.size() < 3) return std::nullopt;
    for (const std::string& candidate : candidates) {
        if (candidate.size() > word.size() && lower(candidate).compare(0, word.size(), lower(word)) == 0) {
            if (prefixed) return std::nullopt;
            prefixed = candidate;
        }
    }
    return prefixed;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
    if (const auto name = nearest_name(word, candidates); name && *name != word) return " (did you mean '" + *name + "'?)";
    return "";
}

}  // namespace asmplan
