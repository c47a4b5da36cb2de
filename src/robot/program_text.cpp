// SPDX-License-Identifier: Apache-2.0
#include "robot/program_text.hpp"

#include <fmt/format.h>

#include "util/errors.hpp"

namespace asmplan {

std::string printable_ascii(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (unsigned char c : text) out += (c >= 0x20 && c <= 0x7e) ? static_cast<char>(c) : '?';
    return out;
}

std::vector<std::string> wrap_comment(const std::string& text, std::size_t width) {
    const std::string clean = printable_ascii(text);
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < clean.size()) {
        while (start < clean.size() && clean[start] == ' ') ++start;
        if (start >= clean.size()) break;
        std::size_t end = std::min(clean.size(), start + width);
        if (end < clean.size()) {
            const std::size_t space = clean.rfind(' ', end);
            if (space != std::string::npos && space > start) end = space;
        }
        std::string line = clean.substr(start, end - start);
        while (!line.empty() && line.back() == ' ') line.pop_back();
        lines.push_back(line);
        start = end;
    }
    if (lines.empty()) lines.emplace_back();
    return lines;
}

void check_job_date(const std::string& date, const std::string& field) {
    auto digits = [&](std::size_t at, std::size_t count, int low, int high) {
        int v = 0;
        for (std::size_t k = at; k < at + count; ++k) {
            if (k >= date.size() || date[k] < '0' || date[k] > '9') return false;
            v = v * 10 + (date[k] - '0');
        }
        return v >= low && v <= high;
    };
    const bool ok = date.size() == 16 && date[4] == '/' && date[7] == '/' && date[10] == ' ' && date[13] == ':' &&
                    digits(0, 4, 1970, 9999) && digits(5, 2, 1, 12) && digits(8, 2, 1, 31) && digits(11, 2, 0, 23) &&
                    digits(14, 2, 0, 59);
    if (!ok)
        throw RequestError(field, fmt::format("'{}' is not a date of the form YYYY/MM/DD HH:MM", printable_ascii(date.substr(0, 40))));
}

}  // namespace asmplan
