// SPDX-License-Identifier: Apache-2.0
#include "util/text_table.hpp"

#include <algorithm>

namespace asmplan {

namespace {

// Columns are measured in characters, not bytes: cells may hold "±" (UTF-8).
std::size_t display_width(const std::string& text) {
    std::size_t w = 0;
    for (unsigned char c : text) w += (c & 0xC0) != 0x80;
    return w;
}

}  // namespace

std::string TextTable::render() const {
    std::vector<std::size_t> width(header_.size(), 0);
    auto measure = [&](const std::vector<std::string>& row) {
        for (std::size_t c = 0; c < row.size() && c < width.size(); ++c) width[c] = std::max(width[c], display_width(row[c]));
    };
    measure(header_);
    for (const auto& r : rows_) measure(r);
    std::string out;
    auto line = [&](const std::vector<std::string>& row) {
        std::string text;
        for (std::size_t c = 0; c < width.size(); ++c) {
            const std::string cell = c < row.size() ? row[c] : "";
            text += cell;
            if (c + 1 < width.size()) text += std::string(width[c] - display_width(cell) + 2, ' ');
        }
        while (!text.empty() && text.back() == ' ') text.pop_back();
        out += text + "\n";
    };
    line(header_);
    std::vector<std::string> rule;
    for (std::size_t w : width) rule.emplace_back(w, '-');
    line(rule);
    for (const auto& r : rows_) line(r);
    return out;
}

}  // namespace asmplan
