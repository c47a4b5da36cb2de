// SPDX-License-Identifier: Apache-2.0
#include "constraints/relation_matrix.hpp"

#include <fmt/format.h>

#include <cctype>
#include <sstream>

#include "util/errors.hpp"

namespace asmplan {

namespace {

// Reads an optionally signed one-digit integer at `pos`, skipping spaces before it.
std::optional<int> read_digit(std::string_view text, std::size_t& pos) {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    int sign = 1;
    if (pos < text.size() && (text[pos] == '-' || text[pos] == '+')) {
        sign = text[pos] == '-' ? -1 : 1;
        ++pos;
    }
    if (pos >= text.size() || !std::isdigit(static_cast<unsigned char>(text[pos]))) return std::nullopt;
    const int v = text[pos] - '0';
    ++pos;
    return sign * v;
}

}  // namespace

std::optional<RelationCell> parse_relation_cell(std::string_view text) {
    std::size_t pos = 0;
    const auto a = read_digit(text, pos);
    const auto l = read_digit(text, pos);
    const auto n = read_digit(text, pos);
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    if (!a || !l || !n || pos != text.size()) return std::nullopt;
    if (*a != 0 && *a != 1) return std::nullopt;
    if (*l != -2 && *l != -1 && *l != 1 && *l != 2) return std::nullopt;
    if (*n < -1 || *n > 1) return std::nullopt;
    return RelationCell{*a, *l, *n};
}

std::string format_relation_cell(const RelationCell& c) {
    auto signed_digit = [](int v) { return fmt::format("{}{}", v < 0 ? '-' : ' ', v < 0 ? -v : v); };
    return fmt::format("{}{}{}", c.a, signed_digit(c.l), signed_digit(c.n));
}

int subassembly_style_relation(bool row_radial, bool column_radial) {
    if (!row_radial) return column_radial ? -1 : -2;
    return column_radial ? 2 : 1;
}

RelationMatrix build_relation_matrix(const ShellModel& shell, const std::vector<bool>& radial) {
    const std::size_t n = radial.size();
    RelationMatrix m(n, std::vector<RelationCell>(n));
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
            RelationCell& c = m[i][j];
            c.a = shell.interference_y[i][j];
            c.l = subassembly_style_relation(radial[i], radial[j]);
            const int ci = shell.component_codes[i], cj = shell.component_codes[j];
            c.n = ci < cj ? -1 : ci > cj ? 1 : 0;
        }
    return m;
}

std::string format_relation_table(const RelationMatrix& matrix) {
    std::string out = "    ";
    for (std::size_t j = 0; j < matrix.size(); ++j) out += fmt::format("\t{}", j + 1);
    out += "\n";
    for (std::size_t i = 0; i < matrix.size(); ++i) {
        out += fmt::format("{:>3}", i + 1);
        for (const RelationCell& c : matrix[i]) out += "\t" + format_relation_cell(c);
        out += "\n";
    }
    return out;
}

RelationMatrix parse_relation_table(const std::string& text, const std::string& source) {
    std::istringstream in(text);
    std::string line;
    std::vector<std::string> lines;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") != std::string::npos) lines.push_back(line);
    }
    if (lines.empty()) throw ParseError(fmt::format("{}: the relation table is empty", source));
    // The header holds the column ids 1..n.
    std::istringstream header(lines.front());
    std::size_t n = 0;
    for (std::string id; header >> id; ++n)
        if (id != std::to_string(n + 1))
            throw ParseError(fmt::format("{}: line 1: column {} is headed '{}'; expected {}", source, n + 1, id, n + 1));
    if (lines.size() != n + 1)
        throw ParseError(fmt::format("{}: the header names {} parts but {} rows follow", source, n, lines.size() - 1));
    RelationMatrix m(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::string& row = lines[i + 1];
        std::size_t pos = row.find_first_not_of(" \t");
        std::size_t end = row.find_first_of(" \t", pos);
        const std::string id = row.substr(pos, end - pos);
        if (id != std::to_string(i + 1))
            throw ParseError(fmt::format("{}: row {}: starts with '{}'; expected the part id {}", source, i + 1, id, i + 1));
        // Cells are three digits each; take them three at a time whatever the spacing.
        std::string rest = row.substr(end == std::string::npos ? row.size() : end);
        std::size_t p = 0;
        for (std::size_t j = 0; j < n; ++j) {
            const std::size_t start = p;
            for (int k = 0; k < 3; ++k)
                if (!read_digit(rest, p))
                    throw ParseError(fmt::format("{}: row {}: cell {} is missing or is not 'a l n' (the row has {} "
                                                 "complete cells; the matrix needs {})",
                                                 source, i + 1, j + 1, j, n));
            const auto cell = parse_relation_cell(std::string_view(rest).substr(start, p - start));
            if (!cell)
                throw ParseError(fmt::format("{}: row {}: cell {} '{}' is out of range (a 0/1, l -2/-1/1/2, n -1/0/1)",
                                             source, i + 1, j + 1, rest.substr(start, p - start)));
            m[i].push_back(*cell);
        }
        if (rest.find_first_not_of(" \t", p) != std::string::npos)
            throw ParseError(fmt::format("{}: row {}: more than {} cells", source, i + 1, n));
    }
    return m;
}

}  // namespace asmplan
