// SPDX-License-Identifier: Apache-2.0
#include "io/product_json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string_view>
#include <type_traits>

#include "constraints/relation_matrix.hpp"
#include "io/csv.hpp"
#include "util/file.hpp"
#include "util/json_fields.hpp"
#include "util/errors.hpp"
#include "model/validation.hpp"

namespace asmplan {

using nlohmann::json;

namespace {

// nlohmann parses iteratively but destroys and dumps recursively: a document nested 100,000
// deep would overflow the stack after parsing. No asmplan file nests beyond a few levels.
constexpr int max_json_depth = 64;

void check_depth(const std::string& text, const std::string& source) {
    int depth = 0;
    bool in_string = false;
    std::size_t line = 1;
    for (std::size_t k = 0; k < text.size(); ++k) {
        const char c = text[k];
        if (c == '\n') ++line;
        if (in_string) {
            if (c == '\\') ++k;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > max_json_depth)
                throw ParseError(fmt::format("{}:{}: malformed JSON: nested deeper than {} levels", source, line, max_json_depth));
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

}  // namespace

std::string confined_path(const std::string& base_dir, const std::string& name, const std::string& source, const std::string& field) {
    namespace fs = std::filesystem;
    const fs::path given(name);
    const fs::path normal = given.lexically_normal();
    auto refuse = [&](const char* why) {
        throw ValidationError(fmt::format("{}: {}: '{}' {}; a referenced file must lie in the product file's folder", source, field,
                                          excerpt(name, 80), why));
    };
    if (name.empty()) refuse("is empty");
    if (given.is_absolute()) refuse("is an absolute path");
    if (!normal.empty() && *normal.begin() == "..") refuse("leads out of the folder");
    const fs::path base = fs::path(base_dir.empty() ? "." : base_dir);
    const fs::path full = base / normal;
    std::error_code ec;
    // A symbolic link inside the folder may still point out of it.
    const fs::path real_base = fs::weakly_canonical(base, ec);
    const fs::path real_full = fs::weakly_canonical(full, ec);
    if (!ec) {
        const auto [end, rest] = std::mismatch(real_base.begin(), real_base.end(), real_full.begin(), real_full.end());
        if (end != real_base.end()) refuse("resolves to a file outside the folder");
    }
    return full.string();
}

json parse_json_text(const std::string& text, const std::string& source) {
    check_depth(text, source);
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        // nlohmann reports a byte offset; people read lines and columns.
        std::size_t line = 1, column = 1;
        const std::size_t limit = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
        for (std::size_t k = 0; k < limit; ++k) {
            if (text[k] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        std::string what = e.what();
        const auto pos = what.find("parse error");
        if (pos != std::string::npos) what = what.substr(pos);
        throw ParseError(fmt::format("{}:{}:{}: malformed JSON: {}", source, line, column, excerpt(what, 200)));
    } catch (const json::exception& e) {
        // e.g. a number beyond double range (1e400): out_of_range 406.
        std::string what = e.what();
        const auto pos = what.find("] ");
        throw ParseError(fmt::format("{}: malformed JSON: {}", source, excerpt(pos == std::string::npos ? what : what.substr(pos + 2), 200)));
    }
}

namespace {

// The part attributes, listed once for reading and writing.
struct NumberAttribute {
    const char* key;
    std::optional<double> PartAttributes::*member;
};
struct TextAttribute {
    const char* key;
    std::optional<std::string> PartAttributes::*member;
};
const NumberAttribute attribute_numbers[] = {
    {"mass", &PartAttributes::mass},         {"length", &PartAttributes::length},
    {"breadth", &PartAttributes::breadth},   {"height", &PartAttributes::height},
    {"diameter", &PartAttributes::diameter}, {"head_size_1", &PartAttributes::head_size_1},
    {"head_size_2", &PartAttributes::head_size_2}};
const TextAttribute attribute_texts[] = {{"shape", &PartAttributes::shape},
                                         {"fastener_type", &PartAttributes::fastener_type},
                                         {"specification", &PartAttributes::specification},
                                         {"head_type", &PartAttributes::head_type}};

class Reader {
public:
    explicit Reader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& message) const {
        throw ValidationError(fmt::format("{}: {}: {}", source_, field, message));
    }

    static std::string kind(const json& v) { return v.type_name(); }

    const json& member(const json& obj, const std::string& key, const std::string& path) const {
        if (!obj.contains(key)) fail(path, fmt::format("required field '{}' is missing", key));
        return obj.at(key);
    }

    void only_keys(const json& obj, const std::string& path,
                   std::initializer_list<const char*> allowed) const {
        for (const auto& [key, value] : obj.items()) {
            bool ok = false;
            for (const char* a : allowed) ok = ok || key == a;
            if (!ok) {
                std::string list;
                for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
                fail(path.empty() ? key : fmt::format("{}.{}", path, key),
                     fmt::format("unknown field (expected one of: {})", list));
            }
        }
    }

    std::string string_field(const json& v, const std::string& path) const {
        if (!v.is_string()) fail(path, fmt::format("expected a string, got {}", kind(v)));
        return v.get<std::string>();
    }

    int int_field(const json& v, const std::string& path) const {
        return int_field_at(v, [&] { return path; });
    }

    // `path` makes the field's path, only when the field is refused: a 2,000-part matrix has
    // four million cells.
    template <typename PathOf>
    int int_field_at(const json& v, const PathOf& path) const {
        if (!v.is_number_integer())
            fail(path(), fmt::format("expected an integer, got {} {}", kind(v), v.dump()));
        const auto wide = v.get<long long>();
        if (v.is_number_unsigned() ? v.get<unsigned long long>() > 1000000000ULL : (wide < -1000000000LL || wide > 1000000000LL))
            fail(path(), fmt::format("integer {} is out of range", v.dump()));
        return static_cast<int>(wide);
    }

    bool bool_field(const json& v, const std::string& path) const {
        if (!v.is_boolean()) fail(path, fmt::format("expected true or false, got {}", v.dump()));
        return v.get<bool>();
    }

    template <typename T, typename PathOf>
    T cell_value(const json& v, const PathOf& path) const {
        if constexpr (std::is_same_v<T, int>) {
            return int_field_at(v, path);
        } else {
            if (!v.is_number()) fail(path(), fmt::format("expected a number, got {}", v.dump()));
            return v.get<double>();
        }
    }

    // An n x n matrix, as rows or, for large products, as its non-zero cells:
    //   {"entries": [[i, j, value], ...]}  (1-based part ids; every other cell is 0).
    template <typename T>
    std::vector<std::vector<T>> matrix(const json& v, const std::string& path, int n) const {
        if (v.is_object()) return sparse_matrix<T>(v, path, n);
        if (!v.is_array())
            fail(path, fmt::format("expected a matrix (array of rows, or an object with 'entries'), got {}", kind(v)));
        std::vector<std::vector<T>> m;
        for (std::size_t i = 0; i < v.size(); ++i) {
            const json& row = v[i];
            const std::string row_path = fmt::format("{}[{}]", path, i);
            if (!row.is_array()) fail(row_path, fmt::format("expected a row (array), got {}", kind(row)));
            std::vector<T> r;
            r.reserve(row.size());
            for (std::size_t j = 0; j < row.size(); ++j)
                r.push_back(cell_value<T>(row[j], [&] { return fmt::format("{}[{}]", row_path, j); }));
            m.push_back(std::move(r));
        }
        return m;
    }

    template <typename T>
    std::vector<std::vector<T>> sparse_matrix(const json& v, const std::string& path, int n) const {
        only_keys(v, path, {"entries"});
        const json& entries = member(v, "entries", path);
        const std::string epath = path + ".entries";
        if (!entries.is_array()) fail(epath, fmt::format("expected an array of [row id, column id, value], got {}", kind(entries)));
        const auto un = static_cast<std::size_t>(n);
        std::vector<std::vector<T>> m(un, std::vector<T>(un, T{}));
        std::vector<std::vector<bool>> given(un, std::vector<bool>(un, false));
        for (std::size_t k = 0; k < entries.size(); ++k) {
            auto cell = [&](std::string_view suffix = "") { return fmt::format("{}[{}]{}", epath, k, suffix); };
            const json& e = entries[k];
            if (!e.is_array() || e.size() != 3)
                fail(cell(), fmt::format("expected [row id, column id, value], got {}", kind(e)));
            const int i = cell_value<int>(e[0], [&] { return cell("[0]"); });
            const int j = cell_value<int>(e[1], [&] { return cell("[1]"); });
            if (i < 1 || i > n) fail(cell("[0]"), fmt::format("row id {} is not a part id (1..{})", i, n));
            if (j < 1 || j > n) fail(cell("[1]"), fmt::format("column id {} is not a part id (1..{})", j, n));
            const auto ui = static_cast<std::size_t>(i - 1), uj = static_cast<std::size_t>(j - 1);
            if (given[ui][uj]) fail(cell(), fmt::format("cell ({}, {}) is given twice", i, j));
            given[ui][uj] = true;
            m[ui][uj] = cell_value<T>(e[2], [&] { return cell("[2]"); });
        }
        return m;
    }

    std::vector<std::string> strings(const json& v, const std::string& path) const {
        std::vector<std::string> out;
        if (v.is_string()) return {v.get<std::string>()};
        if (!v.is_array()) fail(path, fmt::format("expected a string or an array of strings, got {}", kind(v)));
        for (std::size_t k = 0; k < v.size(); ++k)
            out.push_back(string_field(v[k], fmt::format("{}[{}]", path, k)));
        return out;
    }

    Part part(const json& v, const std::string& path) const {
        if (!v.is_object()) fail(path, fmt::format("expected an object, got {}", kind(v)));
        only_keys(v, path, {"id", "name", "type", "count", "base", "tools", "directions", "operation", "attributes", "mounting"});
        Part p;
        p.id = int_field(member(v, "id", path), path + ".id");
        p.name = v.contains("name") ? string_field(v["name"], path + ".name") : fmt::format("part {}", p.id);
        if (v.contains("type")) {
            const std::string t = string_field(v["type"], path + ".type");
            if (t == "functional") p.type = PartType::Functional;
            else if (t == "fastener") p.type = PartType::Fastener;
            else fail(path + ".type", fmt::format("unknown part type '{}' (expected functional or fastener)", t));
        }
        if (v.contains("count")) p.count = int_field(v["count"], path + ".count");
        if (v.contains("base")) p.base = bool_field(v["base"], path + ".base");
        if (v.contains("tools")) p.tools = strings(v["tools"], path + ".tools");
        if (v.contains("directions")) {
            const auto labels = strings(v["directions"], path + ".directions");
            for (std::size_t k = 0; k < labels.size(); ++k) {
                const auto d = parse_direction(labels[k]);
                if (!d)
                    fail(fmt::format("{}.directions[{}]", path, k),
                         fmt::format("unknown direction label '{}' (expected one of +x -x +y -y +z -z)", labels[k]));
                p.directions.push_back(*d);
            }
        }
        if (v.contains("operation")) p.operation = string_field(v["operation"], path + ".operation");
        if (v.contains("attributes")) p.attributes = attributes(v["attributes"], path + ".attributes");
        if (v.contains("mounting")) p.mounting = mounting(v["mounting"], path + ".mounting", p.count);
        return p;
    }

    // One [x, y, z] per item of the part (mm, the assembly frame).
    std::vector<std::array<double, 3>> mounting(const json& v, const std::string& path, int count) const {
        if (!v.is_array()) fail(path, fmt::format("expected an array of [x, y, z] (one per item), got {}", kind(v)));
        if (static_cast<long long>(v.size()) != count)
            fail(path, fmt::format("gives {} positions for a part of count {} (one [x, y, z] per item)", v.size(), count));
        std::vector<std::array<double, 3>> out;
        for (std::size_t k = 0; k < v.size(); ++k) {
            const std::string item = fmt::format("{}[{}]", path, k);
            if (!v[k].is_array() || v[k].size() != 3) fail(item, fmt::format("expected [x, y, z] in mm, got {}", kind(v[k])));
            std::array<double, 3> p{};
            for (std::size_t c = 0; c < 3; ++c) {
                const json& x = v[k][c];
                const std::string field = fmt::format("{}[{}]", item, c);
                if (!x.is_number()) fail(field, fmt::format("expected a number (mm), got {}", x.dump()));
                const double value = x.get<double>();
                if (!std::isfinite(value) || std::abs(value) > 1e5)
                    fail(field, fmt::format("{} mm lies outside [-100000, 100000]", x.dump()));
                p[c] = value;
            }
            out.push_back(p);
        }
        return out;
    }

    PartAttributes attributes(const json& v, const std::string& path) const {
        if (!v.is_object()) fail(path, fmt::format("expected an object, got {}", kind(v)));
        for (const auto& [field, value] : v.items()) {
            // A named copy: clang 14 cannot capture a structured binding in a lambda.
            const std::string& key = field;
            const bool known = std::any_of(std::begin(attribute_numbers), std::end(attribute_numbers), [&](const auto& f) { return key == f.key; }) ||
                               std::any_of(std::begin(attribute_texts), std::end(attribute_texts), [&](const auto& f) { return key == f.key; });
            if (!known) {
                std::string list;
                for (const auto& f : attribute_numbers) list += std::string(list.empty() ? "" : ", ") + f.key;
                for (const auto& f : attribute_texts) list += std::string(", ") + f.key;
                fail(fmt::format("{}.{}", path, key), fmt::format("unknown field (expected one of: {})", list));
            }
        }
        PartAttributes a;
        for (const auto& f : attribute_numbers) {
            if (!v.contains(f.key)) continue;
            const json& x = v[f.key];
            if (!x.is_number()) fail(path + "." + f.key, fmt::format("expected a number, got {}", x.dump()));
            if (x.get<double>() < 0) fail(path + "." + f.key, fmt::format("must be >= 0; got {}", x.dump()));
            a.*f.member = x.get<double>();
        }
        for (const auto& f : attribute_texts)
            if (v.contains(f.key)) a.*f.member = string_field(v[f.key], path + "." + f.key);
        return a;
    }

    // `base_dir` resolves a relation matrix given as the name of a Figure 4 table file.
    ShellModel shell(const json& v, int n, const std::string& base_dir = ".") const {
        const std::string path = "shell";
        if (!v.is_object()) fail(path, fmt::format("expected an object, got {}", kind(v)));
        only_keys(v, path, {"foundation", "component_codes", "relation_matrix", "interference_y", "radial_direction"});
        ShellModel s;
        if (v.contains("radial_direction")) {
            const std::string text = string_field(v["radial_direction"], path + ".radial_direction");
            const auto d = parse_direction(text);
            if (!d || (*d != Direction::PlusX && *d != Direction::MinusX))
                fail(path + ".radial_direction",
                     fmt::format("'{}' is not +x or -x (the direction radial parts move in before they move along Y)", text));
            s.radial_direction = *d;
        }
        if (v.contains("foundation")) {
            s.foundation = int_field(v["foundation"], path + ".foundation");
            if (s.foundation < 1 || s.foundation > n)
                fail(path + ".foundation", fmt::format("part id {} does not exist (1..{})", s.foundation, n));
        }
        const json& codes = member(v, "component_codes", path);
        if (!codes.is_array()) fail(path + ".component_codes", "expected an array with one integer per part");
        for (std::size_t k = 0; k < codes.size(); ++k)
            s.component_codes.push_back(int_field(codes[k], fmt::format("{}.component_codes[{}]", path, k)));
        if (static_cast<int>(s.component_codes.size()) != n)
            fail(path + ".component_codes",
                 fmt::format("has {} entries; the product has {} parts", s.component_codes.size(), n));
        const bool has_matrix = v.contains("relation_matrix"), has_a = v.contains("interference_y");
        if (has_matrix == has_a)
            fail(path, "give exactly one of 'relation_matrix' (Figure 4 cells) and 'interference_y' (a_ij)");
        if (has_a) {
            s.interference_y = matrix<int>(v["interference_y"], path + ".interference_y", n);
            return s;
        }
        const json& rows = v["relation_matrix"];
        const std::string mpath = path + ".relation_matrix";
        if (rows.is_string()) {
            // The paper's layout in a text file beside the product (docs/shell-products.md).
            const std::string file = confined_path(base_dir, rows.get<std::string>(), source_, path + ".relation_matrix");
            s.relation_matrix = parse_relation_table(read_text_file(file), file);
            if (static_cast<int>(s.relation_matrix.size()) != n)
                fail(mpath, fmt::format("{} holds {} rows; the product has {} parts", file, s.relation_matrix.size(), n));
            for (const auto& row : s.relation_matrix) {
                std::vector<int> a_row;
                a_row.reserve(row.size());
                for (const RelationCell& c : row) a_row.push_back(c.a);
                s.interference_y.push_back(std::move(a_row));
            }
            return s;
        }
        if (!rows.is_array() || static_cast<int>(rows.size()) != n)
            fail(mpath, fmt::format("expected {} rows of {} cells", n, n));
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const std::string rpath = fmt::format("{}[{}]", mpath, i);
            if (!rows[i].is_array() || static_cast<int>(rows[i].size()) != n)
                fail(rpath, fmt::format("expected a row of {} cells, got {}", n,
                                        rows[i].is_array() ? std::to_string(rows[i].size()) + " cells" : kind(rows[i])));
            std::vector<RelationCell> row;
            std::vector<int> a_row;
            for (std::size_t j = 0; j < rows[i].size(); ++j) {
                const std::string cpath = fmt::format("{}[{}]", rpath, j);
                const auto cell = parse_relation_cell(string_field(rows[i][j], cpath));
                if (!cell)
                    fail(cpath, fmt::format("'{}' is not a cell 'a l n' with a 0/1, l -2/-1/1/2, n -1/0/1 "
                                            "(as in Song et al. 2014 Figure 4, e.g. \"0-2 0\" or \"1 2-1\")",
                                            rows[i][j].get<std::string>()));
                row.push_back(*cell);
                a_row.push_back(cell->a);
            }
            s.relation_matrix.push_back(std::move(row));
            s.interference_y.push_back(std::move(a_row));
        }
        return s;
    }

    SubassemblyKind subassembly_kind(const json& v, const std::string& path) const {
        const std::string text = string_field(v, path);
        if (text == "axial") return SubassemblyKind::Axial;
        if (text == "radial") return SubassemblyKind::Radial;
        fail(path, fmt::format("'{}' is not a subassembly kind (expected axial or radial)", text));
    }

private:
    std::string source_;
};

}  // namespace

ShellModel shell_from_json(const json& doc, const std::string& source, int part_count) {
    return Reader(source).shell(doc, part_count);
}

json shell_to_json(const ShellModel& shell) {
    json j;
    if (shell.foundation > 0) j["foundation"] = shell.foundation;
    j["component_codes"] = shell.component_codes;
    if (shell.radial_direction != Direction::PlusX) j["radial_direction"] = std::string(to_string(shell.radial_direction));
    if (!shell.relation_matrix.empty()) {
        json rows = json::array();
        for (const auto& row : shell.relation_matrix) {
            json cells = json::array();
            for (const RelationCell& c : row) cells.push_back(format_relation_cell(c));
            rows.push_back(cells);
        }
        j["relation_matrix"] = rows;
    } else {
        j["interference_y"] = shell.interference_y;
    }
    return j;
}

Product parse_product(const std::string& text, const std::string& source, const std::string& base_dir) {
    const json doc = parse_json_text(text, source);
    Reader r(source);
    if (!doc.is_object()) r.fail("(top level)", fmt::format("expected an object, got {}", doc.type_name()));
    r.only_keys(doc, "", {"format", "version", "name", "description", "parts", "precedence", "stability",
                          "contact", "interference", "transition_cost", "subassemblies", "shell", "provenance"});
    if (doc.contains("format") && r.string_field(doc["format"], "format") != "asmplan-product")
        r.fail("format", fmt::format("is '{}'; expected 'asmplan-product'", doc["format"].get<std::string>()));
    if (doc.contains("version")) {
        const int version = r.int_field(doc["version"], "version");
        if (version != product_format_version)
            r.fail("version", fmt::format("format version {} is not supported (this build reads version {})",
                                          version, product_format_version));
    }
    Product p;
    p.source = source;
    p.name = doc.contains("name") ? r.string_field(doc["name"], "name")
                                  : std::filesystem::path(source).stem().string();
    if (doc.contains("description")) p.description = r.string_field(doc["description"], "description");
    const json& parts = r.member(doc, "parts", "(top level)");
    if (!parts.is_array()) r.fail("parts", fmt::format("expected an array, got {}", parts.type_name()));
    // Before any n x n matrix is built from it.
    if (parts.size() > static_cast<std::size_t>(max_supported_parts))
        r.fail("parts", fmt::format("{} parts; at most {} are supported", parts.size(), max_supported_parts));
    for (std::size_t k = 0; k < parts.size(); ++k) p.parts.push_back(r.part(parts[k], fmt::format("parts[{}]", k)));
    const int n = p.size();

    if (doc.contains("shell")) p.shell = r.shell(doc["shell"], n, base_dir);
    // A shell product's order comes from its relation matrix; a precedence matrix is optional.
    const json no_entries = {{"entries", json::array()}};
    const json& precedence = p.shell && !doc.contains("precedence") ? no_entries : r.member(doc, "precedence", "(top level)");
    if (precedence.is_string()) {
        // The papers' code keeps the precedence matrix in a CSV file beside the script.
        p.precedence = read_matrix_csv(confined_path(base_dir, precedence.get<std::string>(), source, "precedence"));
    } else {
        p.precedence = r.matrix<int>(precedence, "precedence", n);
    }
    if (doc.contains("stability"))
        p.stability = r.matrix<int>(doc["stability"], "stability", n);
    else
        p.stability.assign(static_cast<std::size_t>(n), std::vector<int>(static_cast<std::size_t>(n), 0));
    if (doc.contains("contact")) p.contact = r.matrix<int>(doc["contact"], "contact", n);
    if (doc.contains("interference")) {
        const json& inter = doc["interference"];
        if (!inter.is_object()) r.fail("interference", "expected an object keyed by direction (+x, -x, ...)");
        for (const auto& [label, m] : inter.items()) {
            const auto d = parse_direction(label);
            if (!d)
                r.fail("interference." + label,
                       fmt::format("unknown direction label '{}' (expected one of +x -x +y -y +z -z)", label));
            if (p.interference.count(*d)) r.fail("interference." + label, "direction given twice");
            p.interference[*d] = r.matrix<int>(m, "interference." + label, n);
        }
    }
    if (doc.contains("transition_cost")) p.transition_cost = r.matrix<double>(doc["transition_cost"], "transition_cost", n);
    if (doc.contains("subassemblies")) {
        const json& subs = doc["subassemblies"];
        if (!subs.is_array()) r.fail("subassemblies", "expected an array");
        for (std::size_t s = 0; s < subs.size(); ++s) {
            const std::string path = fmt::format("subassemblies[{}]", s);
            if (!subs[s].is_object()) r.fail(path, "expected an object with name and parts");
            r.only_keys(subs[s], path, {"name", "parts", "kind"});
            Subassembly sub;
            sub.name = subs[s].contains("name") ? r.string_field(subs[s]["name"], path + ".name")
                                                : fmt::format("S{}", s + 1);
            const json& ids = r.member(subs[s], "parts", path);
            if (!ids.is_array()) r.fail(path + ".parts", "expected an array of part ids");
            for (std::size_t k = 0; k < ids.size(); ++k)
                sub.parts.push_back(r.int_field(ids[k], fmt::format("{}.parts[{}]", path, k)));
            if (subs[s].contains("kind")) sub.kind = r.subassembly_kind(subs[s]["kind"], path + ".kind");
            p.subassemblies.push_back(std::move(sub));
        }
    }
    if (doc.contains("provenance")) p.provenance = doc["provenance"];
    require_valid(p);
    return p;
}

Product read_product_file(const std::string& path) {
    const std::string text = read_text_file(path);
    return parse_product(text, path, std::filesystem::path(path).parent_path().string().empty()
                                         ? std::string(".")
                                         : std::filesystem::path(path).parent_path().string());
}

json attributes_to_json(const PartAttributes& a) {
    json j = json::object();
    for (const auto& f : attribute_numbers)
        if (a.*f.member) j[f.key] = *(a.*f.member);
    for (const auto& f : attribute_texts)
        if (a.*f.member) j[f.key] = *(a.*f.member);
    return j;
}

namespace {

// Rows for a product small enough to read by eye; beyond, the non-zero cells of a sparse matrix
// and the rows of a dense one.
template <typename T>
json matrix_to_json(const std::vector<std::vector<T>>& m) {
    if (m.size() <= static_cast<std::size_t>(dense_matrix_parts)) return m;
    std::size_t non_zero = 0;
    for (const auto& row : m) non_zero += static_cast<std::size_t>(std::count_if(row.begin(), row.end(), [](T v) { return v != T{}; }));
    // An entry spells three numbers and a cell of a row one: rows are the smaller file once a
    // third of the cells are non-zero (a travel-cost matrix, say).
    if (3 * non_zero >= m.size() * m.size()) {
        if constexpr (std::is_floating_point_v<T>) {
            // Whole costs as integers, "7" rather than "7.0": they read back as the same double.
            json rows = json::array();
            for (const auto& row : m) {
                json r = json::array();
                for (const T v : row) {
                    if (v == std::floor(v) && std::abs(v) < 1e15) r.push_back(static_cast<long long>(v));
                    else r.push_back(v);
                }
                rows.push_back(std::move(r));
            }
            return rows;
        }
        return m;
    }
    json entries = json::array();
    for (std::size_t i = 0; i < m.size(); ++i)
        for (std::size_t j = 0; j < m[i].size(); ++j)
            if (m[i][j] != T{}) entries.push_back({static_cast<int>(i + 1), static_cast<int>(j + 1), m[i][j]});
    return {{"entries", entries}};
}

}  // namespace

json product_to_json(const Product& product) {
    json doc;
    doc["format"] = "asmplan-product";
    doc["version"] = product_format_version;
    doc["name"] = product.name;
    if (!product.description.empty()) doc["description"] = product.description;
    json parts = json::array();
    for (const Part& p : product.parts) {
        json jp;
        jp["id"] = p.id;
        jp["name"] = p.name;
        jp["type"] = std::string(to_string(p.type));
        jp["count"] = p.count;
        jp["base"] = p.base;
        jp["tools"] = p.tools;
        json dirs = json::array();
        for (Direction d : p.directions) dirs.push_back(std::string(to_string(d)));
        jp["directions"] = dirs;
        jp["operation"] = p.operation;
        if (!p.attributes.empty()) jp["attributes"] = attributes_to_json(p.attributes);
        if (!p.mounting.empty()) jp["mounting"] = p.mounting;
        parts.push_back(jp);
    }
    doc["parts"] = parts;
    doc["precedence"] = matrix_to_json(product.precedence);
    doc["stability"] = matrix_to_json(product.stability);
    if (!product.contact.empty()) doc["contact"] = matrix_to_json(product.contact);
    if (!product.interference.empty()) {
        json inter = json::object();
        for (const auto& [d, m] : product.interference) inter[std::string(to_string(d))] = matrix_to_json(m);
        doc["interference"] = inter;
    }
    if (product.transition_cost) doc["transition_cost"] = matrix_to_json(*product.transition_cost);
    if (!product.subassemblies.empty()) {
        json subs = json::array();
        for (const auto& s : product.subassemblies) {
            json js = {{"name", s.name}, {"parts", s.parts}};
            if (s.kind != SubassemblyKind::Unspecified) js["kind"] = std::string(to_string(s.kind));
            subs.push_back(js);
        }
        doc["subassemblies"] = subs;
    }
    if (product.shell) doc["shell"] = shell_to_json(*product.shell);
    if (!product.provenance.empty()) doc["provenance"] = product.provenance;
    return doc;
}

std::string product_file_text(const Product& product, std::uintmax_t limit) {
    // Indented for a product a person reads; one line beyond, where indenting a dense matrix
    // would put each of its millions of cells on a line of its own.
    const int indent = product.size() <= dense_matrix_parts ? 2 : -1;
    std::string text = product_to_json(product).dump(indent) + "\n";
    if (text.size() > limit)
        throw ValidationError(
            fmt::format("product '{}' would be a file of {:.0f} MiB; asmplan reads files of at most {:.0f} MiB, so it is "
                        "not written (fewer parts, or sparser matrices)",
                        product.name, static_cast<double>(text.size()) / (1 << 20), static_cast<double>(limit) / (1 << 20)));
    return text;
}

void write_product_file(const std::string& path, const Product& product) {
    write_text_file_atomic(path, product_file_text(product));
}

}  // namespace asmplan
