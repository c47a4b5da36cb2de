// SPDX-License-Identifier: Apache-2.0
#include "io/sop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "util/file.hpp"
#include "util/json_fields.hpp"
#include "util/errors.hpp"

namespace asmplan {

namespace {

struct Token {
    std::string text;
    int line = 0;
};

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string trimmed(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

}  // namespace

Product parse_sop(const std::string& text, const std::string& source) {
    auto fail = [&](int line, const std::string& message) -> void {
        throw ValidationError(line > 0 ? fmt::format("{}:{}: {}", source, line, message) : fmt::format("{}: {}", source, message));
    };
    std::string name = std::filesystem::path(source).stem().string();
    std::string comment;
    long long dimension = -1;
    std::vector<Token> numbers;
    bool in_section = false, header_form = false;
    std::istringstream in(text);
    std::string raw;
    for (int line = 1; std::getline(in, raw); ++line) {
        const std::string s = trimmed(raw);
        if (s.empty()) continue;
        if (!in_section && (std::isalpha(static_cast<unsigned char>(s[0])) != 0)) {
            header_form = true;
            const auto colon = s.find(':');
            const std::string key = upper(trimmed(s.substr(0, colon)));
            const std::string value = colon == std::string::npos ? "" : trimmed(s.substr(colon + 1));
            if (key == "EDGE_WEIGHT_SECTION") {
                in_section = true;
            } else if (key == "EOF") {
                break;
            } else if (key == "NAME") {
                if (!value.empty()) name = value;
            } else if (key == "COMMENT") {
                comment += (comment.empty() ? "" : " ") + value;
            } else if (key == "TYPE") {
                if (upper(value) != "SOP") fail(line, fmt::format("TYPE: '{}': only SOP files are read here", excerpt(value, 40)));
            } else if (key == "DIMENSION") {
                try {
                    std::size_t used = 0;
                    dimension = std::stoll(value, &used);
                    if (used != value.size()) throw std::invalid_argument(value);
                } catch (const std::exception&) {
                    fail(line, fmt::format("DIMENSION: '{}' is not an integer", excerpt(value, 40)));
                }
            } else if (key == "EDGE_WEIGHT_TYPE") {
                if (upper(value) != "EXPLICIT") fail(line, fmt::format("EDGE_WEIGHT_TYPE: '{}': an SOP matrix is EXPLICIT", excerpt(value, 40)));
            } else if (key == "EDGE_WEIGHT_FORMAT") {
                if (upper(value) != "FULL_MATRIX") fail(line, fmt::format("EDGE_WEIGHT_FORMAT: '{}': only FULL_MATRIX is read", excerpt(value, 40)));
            } else {
                fail(line, fmt::format("unknown TSPLIB keyword '{}'", excerpt(key, 40)));
            }
            continue;
        }
        if (!in_section && header_form) fail(line, "numbers before EDGE_WEIGHT_SECTION");
        std::istringstream words(s);
        for (std::string w; words >> w;) {
            if (upper(w) == "EOF") break;
            numbers.push_back({w, line});
        }
    }
    // The section of a TSPLIB SOP file opens with the dimension again.
    // That number must be the dimension: a section that opens with another is a different
    // matrix from the one the header declares.
    if (header_form && !numbers.empty() && dimension > 0 &&
        numbers.size() == static_cast<std::size_t>(dimension * dimension + 1)) {
        if (numbers.front().text != std::to_string(dimension))
            fail(numbers.front().line, fmt::format("EDGE_WEIGHT_SECTION opens with {}, but DIMENSION is {}",
                                                   excerpt(numbers.front().text, 20), dimension));
        numbers.erase(numbers.begin());
    } else if (header_form && numbers.size() > 1) {
        const auto k = static_cast<long long>(std::llround(std::sqrt(static_cast<double>(numbers.size() - 1))));
        if (k * k + 1 == static_cast<long long>(numbers.size()) && numbers.front().text == std::to_string(k))
            fail(numbers.front().line,
                 fmt::format("DIMENSION is {}, but EDGE_WEIGHT_SECTION opens with {} and holds a {} x {} matrix", dimension, k, k,
                             k));
    }
    const auto n = static_cast<long long>(std::llround(std::sqrt(static_cast<double>(numbers.size()))));
    if (numbers.empty()) fail(0, "no matrix: expected n lines of n integers (or a TSPLIB SOP file)");
    if (n * n != static_cast<long long>(numbers.size())) {
        // Name the row that is off: the line whose count differs from most lines'.
        std::map<int, int> per_line;
        for (const Token& t : numbers) ++per_line[t.line];
        std::map<int, int> counts;
        for (const auto& [line, c] : per_line) ++counts[c];
        const int usual = std::max_element(counts.begin(), counts.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
        for (const auto& [line, c] : per_line)
            if (c != usual && !header_form)
                fail(line, fmt::format("{} numbers on this line, {} on most others: {} numbers are not a square matrix", c, usual, numbers.size()));
        fail(numbers.back().line, fmt::format("{} numbers are not a square matrix", numbers.size()));
    }
    if (dimension >= 0 && dimension != n) fail(0, fmt::format("DIMENSION is {} but the matrix is {} x {}", dimension, n, n));
    if (n < 2) fail(0, "an SOP has at least two nodes, the start and the end");
    if (n > max_part_count) fail(0, fmt::format("{} nodes: at most {} are read", n, max_part_count));
    const auto size = static_cast<std::size_t>(n);
    Product p;
    p.name = name;
    p.description = fmt::format("TSPLIB sequential ordering problem {} ({} nodes){}", name, n, comment.empty() ? "" : ": " + comment);
    p.source = source;
    p.precedence.assign(size, std::vector<int>(size, 0));
    p.stability.assign(size, std::vector<int>(size, 0));
    RealMatrix cost(size, std::vector<double>(size, 0));
    for (std::size_t i = 0; i < size; ++i)
        for (std::size_t j = 0; j < size; ++j) {
            const Token& t = numbers[i * size + j];
            long long v = 0;
            try {
                std::size_t used = 0;
                v = std::stoll(t.text, &used);
                if (used != t.text.size()) throw std::invalid_argument(t.text);
            } catch (const std::exception&) {
                fail(t.line, fmt::format("entry ({}, {}): '{}' is not an integer", i + 1, j + 1, excerpt(t.text, 40)));
            }
            if (v < -1 || v > 1000000000) fail(t.line, fmt::format("entry ({}, {}): {} is neither -1 nor a cost in [0, 10^9]", i + 1, j + 1, v));
            if (v == -1) {
                if (i == j) fail(t.line, fmt::format("entry ({0}, {0}): node {0} cannot come before itself", i + 1));
                p.precedence[i][j] = 1;
            } else {
                cost[i][j] = static_cast<double>(v);
            }
        }
    // Node 1 starts and node n ends every path.
    for (std::size_t i = 1; i < size; ++i) p.precedence[i][0] = 1;
    for (std::size_t j = 0; j + 1 < size; ++j) p.precedence[size - 1][j] = 1;
    p.transition_cost = cost;
    for (std::size_t k = 0; k < size; ++k) {
        Part part;
        part.id = static_cast<int>(k) + 1;
        part.name = fmt::format("node {}", k + 1);
        part.base = k == 0;
        part.operation = "visit";
        p.parts.push_back(part);
    }
    p.provenance = {{"source", source},
                    {"format", sop_format},
                    {"objective", sop_objective},
                    {"note", "read from a TSPLIB sequential ordering problem: node 1 first, the last node last, the -1 "
                             "entries as precedence (j before i), the other entries as transition costs"}};
    return p;
}

Product read_sop_file(const std::string& path) { return parse_sop(read_text_file(path), path); }

bool is_sop_product(const Product& product) {
    return product.provenance.is_object() && product.provenance.value("format", std::string()) == sop_format;
}

long long sop_path_cost(const Product& product, const std::vector<int>& ids) {
    long long total = 0;
    if (!product.transition_cost) return 0;
    for (std::size_t k = 0; k + 1 < ids.size(); ++k)
        total += std::llround((*product.transition_cost)[static_cast<std::size_t>(ids[k] - 1)][static_cast<std::size_t>(ids[k + 1] - 1)]);
    return total;
}

}  // namespace asmplan
