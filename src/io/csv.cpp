// SPDX-License-Identifier: Apache-2.0
#include "io/csv.hpp"

#include <fmt/format.h>

#include <charconv>
#include <sstream>

#include "util/file.hpp"
#include "util/json_fields.hpp"
#include "util/errors.hpp"
#include "model/product.hpp"

namespace asmplan {

IntMatrix parse_matrix_csv(const std::string& text, const std::string& source) {
    IntMatrix rows;
    std::istringstream in(text);
    std::string line;
    int line_number = 0;
    while (std::getline(in, line)) {
        ++line_number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const auto first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#') continue;
        std::vector<int> row;
        std::size_t pos = 0;
        while (true) {
            const std::size_t comma = line.find(',', pos);
            const std::size_t end = comma == std::string::npos ? line.size() : comma;
            std::size_t b = pos, e = end;
            while (b < e && (line[b] == ' ' || line[b] == '\t')) ++b;
            while (e > b && (line[e - 1] == ' ' || line[e - 1] == '\t')) --e;
            int value = 0;
            const auto [ptr, ec] = std::from_chars(line.data() + b, line.data() + e, value);
            if (b == e || ec != std::errc() || ptr != line.data() + e)
                throw ParseError(fmt::format("{}:{}:{}: cell '{}' is not an integer", source,
                                             line_number, b + 1, excerpt(line.substr(b, e - b), 20)));
            row.push_back(value);
            if (row.size() > static_cast<std::size_t>(max_supported_parts))
                throw ParseError(fmt::format("{}:{}: more than {} cells in a row", source, line_number, max_supported_parts));
            if (comma == std::string::npos) break;
            pos = comma + 1;
        }
        rows.push_back(std::move(row));
        if (rows.size() > static_cast<std::size_t>(max_supported_parts))
            throw ParseError(fmt::format("{}:{}: more than {} rows; a product has at most {} parts", source, line_number,
                                         max_supported_parts, max_supported_parts));
    }
    if (rows.empty()) throw ParseError(fmt::format("{}: no matrix rows", source));
    return rows;
}

IntMatrix read_matrix_csv(const std::string& path) {
    return parse_matrix_csv(read_text_file(path), path);
}

}  // namespace asmplan
