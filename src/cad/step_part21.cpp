// SPDX-License-Identifier: Apache-2.0
// The exchange structure's syntax follows ISO 10303-21 (clause 6: tokens; clause 8: the header
// and data sections; clause 12: entity instances, simple and complex). The units follow ISO
// 10303-41's si_unit (a prefix and one of the SI names) and conversion_based_unit (a measure
// with a unit). Departures, each toward accepting what CAD systems write: an exponent may be a
// lower-case e, a keyword may hold '-', and a file may end without its final keyword's ';'
// after END-ISO-10303-21. Edition 3's ANCHOR, REFERENCE and SIGNATURE sections are refused:
// OpenCASCADE does not read them.
#include "cad/step_part21.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <unordered_map>

#include "util/errors.hpp"

namespace asmplan {

namespace {

enum class Kind {
    Keyword,
    Reference,
    Integer,
    Real,
    String,
    Enumeration,
    Binary,
    Unset,
    Derived,
    Open,
    Close,
    Comma,
    Equals,
    Semicolon,
    End
};

struct Token {
    Kind kind = Kind::End;
    std::size_t at = 0;
    std::string_view text;  // a keyword, or an enumeration's name without its dots
    double number = 0;
    long long reference = 0;
};

bool is_keyword_start(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == '!'; }
bool is_keyword_char(char c) { return is_keyword_start(c) || (c >= '0' && c <= '9') || c == '-'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

class Lexer {
public:
    Lexer(const std::string& text, const std::string& source) : text_(text), source_(source) {}

    [[noreturn]] void fail(std::size_t at, const std::string& message) const {
        const long line =
            1 + std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(std::min(at, text_.size())), '\n');
        throw ParseError(fmt::format("{}:{}: {}", source_, line, message));
    }

    Token next() {
        skip_space_and_comments();
        Token t;
        t.at = pos_;
        if (pos_ >= text_.size()) return t;
        const char c = text_[pos_];
        switch (c) {
            case '(':
                ++pos_;
                t.kind = Kind::Open;
                return t;
            case ')':
                ++pos_;
                t.kind = Kind::Close;
                return t;
            case ',':
                ++pos_;
                t.kind = Kind::Comma;
                return t;
            case '=':
                ++pos_;
                t.kind = Kind::Equals;
                return t;
            case ';':
                ++pos_;
                t.kind = Kind::Semicolon;
                return t;
            case '$':
                ++pos_;
                t.kind = Kind::Unset;
                return t;
            case '*':
                ++pos_;
                t.kind = Kind::Derived;
                return t;
            default: break;
        }
        if (c == '#') return reference(t);
        if (c == '\'') return string(t);
        if (c == '"') return binary(t);
        if (c == '.' && pos_ + 1 < text_.size() && !is_digit(text_[pos_ + 1])) return enumeration(t);
        if (is_digit(c) || c == '+' || c == '-' || c == '.') return number(t);
        if (is_keyword_start(c)) {
            const std::size_t start = pos_;
            while (pos_ < text_.size() && is_keyword_char(text_[pos_])) ++pos_;
            t.kind = Kind::Keyword;
            t.text = std::string_view(text_).substr(start, pos_ - start);
            return t;
        }
        fail(pos_, is_keyword_char(c) || std::ispunct(static_cast<unsigned char>(c))
                       ? fmt::format("unexpected character '{}'", c)
                       : fmt::format("unexpected byte 0x{:02X}", static_cast<unsigned char>(c)));
    }

private:
    void skip_space_and_comments() {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
                ++pos_;
            } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
                const std::size_t end = text_.find("*/", pos_ + 2);
                if (end == std::string::npos) fail(pos_, "a comment '/*' is never closed");
                pos_ = end + 2;
            } else {
                return;
            }
        }
    }

    Token reference(Token t) {
        const std::size_t start = ++pos_;
        long long value = 0;
        while (pos_ < text_.size() && is_digit(text_[pos_])) {
            value = value * 10 + (text_[pos_] - '0');
            if (value > std::numeric_limits<int>::max()) fail(start - 1, "an entity number beyond 2147483647");
            ++pos_;
        }
        if (pos_ == start) fail(start - 1, "'#' without an entity number");
        t.kind = Kind::Reference;
        t.reference = value;
        return t;
    }

    Token string(Token t) {
        ++pos_;
        while (true) {
            const std::size_t quote = text_.find('\'', pos_);
            if (quote == std::string::npos) fail(t.at, "a string is never closed");
            pos_ = quote + 1;
            if (pos_ < text_.size() && text_[pos_] == '\'') {
                ++pos_;  // '' is a quote inside the string
                continue;
            }
            break;
        }
        t.kind = Kind::String;
        return t;
    }

    Token binary(Token t) {
        const std::size_t end = text_.find('"', pos_ + 1);
        if (end == std::string::npos) fail(t.at, "a binary value is never closed");
        for (std::size_t k = pos_ + 1; k < end; ++k)
            if (!std::isxdigit(static_cast<unsigned char>(text_[k])))
                fail(k, "a binary value holds a character that is not hexadecimal");
        pos_ = end + 1;
        t.kind = Kind::Binary;
        return t;
    }

    Token enumeration(Token t) {
        const std::size_t start = ++pos_;
        while (pos_ < text_.size() && (is_keyword_char(text_[pos_]) && text_[pos_] != '-')) ++pos_;
        if (pos_ >= text_.size() || text_[pos_] != '.' || pos_ == start) fail(t.at, "an enumeration is not .NAME.");
        t.kind = Kind::Enumeration;
        t.text = std::string_view(text_).substr(start, pos_ - start);
        ++pos_;
        return t;
    }

    Token number(Token t) {
        std::size_t k = pos_;
        bool negative = false;
        if (text_[k] == '+' || text_[k] == '-') negative = text_[k++] == '-';
        const std::size_t digits = k;
        bool real = false;
        while (k < text_.size() && is_digit(text_[k])) ++k;
        if (k < text_.size() && text_[k] == '.') {
            real = true;
            ++k;
            while (k < text_.size() && is_digit(text_[k])) ++k;
        }
        if (k < text_.size() && (text_[k] == 'E' || text_[k] == 'e')) {
            real = true;
            ++k;
            if (k < text_.size() && (text_[k] == '+' || text_[k] == '-')) ++k;
            const std::size_t exponent = k;
            while (k < text_.size() && is_digit(text_[k])) ++k;
            if (k == exponent) fail(t.at, "a number's exponent has no digits");
        }
        if (k == digits || (text_[digits] == '.' && k == digits + 1)) fail(t.at, "a sign or point without digits");
        double value = 0;
        const auto parsed = std::from_chars(text_.data() + digits, text_.data() + k, value);
        const bool negative_exponent = text_.substr(digits, k - digits).find("E-") != std::string::npos ||
                                       text_.substr(digits, k - digits).find("e-") != std::string::npos;
        if (parsed.ec == std::errc::result_out_of_range && negative_exponent)
            value = 0;  // below the smallest double: as good as zero
        else if (parsed.ec != std::errc() || parsed.ptr != text_.data() + k || !std::isfinite(value))
            fail(t.at, fmt::format("the number {} is beyond the range of a double",
                                   text_.substr(pos_, std::min<std::size_t>(k - pos_, 40))));
        pos_ = k;
        t.kind = real ? Kind::Real : Kind::Integer;
        t.number = negative ? -value : value;
        return t;
    }

    const std::string& text_;
    const std::string& source_;
    std::size_t pos_ = 0;
};

bool is_value(Kind k) {
    return k == Kind::Reference || k == Kind::Integer || k == Kind::Real || k == Kind::String || k == Kind::Enumeration ||
           k == Kind::Binary || k == Kind::Unset || k == Kind::Derived;
}

// ISO 10303-41 si_prefix, as powers of ten.
std::optional<int> si_prefix_exponent(std::string_view prefix) {
    static const std::map<std::string_view, int> prefixes{
        {"EXA", 18},  {"PETA", 15},  {"TERA", 12},  {"GIGA", 9},   {"MEGA", 6},  {"KILO", 3},   {"HECTO", 2},   {"DECA", 1},
        {"DECI", -1}, {"CENTI", -2}, {"MILLI", -3}, {"MICRO", -6}, {"NANO", -9}, {"PICO", -12}, {"FEMTO", -15}, {"ATTO", -18}};
    const auto it = prefixes.find(prefix);
    if (it == prefixes.end()) return std::nullopt;
    return it->second;
}

bool is_si_unit_name(std::string_view name) {
    static const std::array<std::string_view, 28> names{
        "METRE",  "GRAM",   "SECOND",         "AMPERE", "KELVIN",  "MOLE",      "CANDELA", "RADIAN", "STERADIAN", "HERTZ",
        "NEWTON", "PASCAL", "JOULE",          "WATT",   "COULOMB", "VOLT",      "FARAD",   "OHM",    "SIEMENS",   "WEBER",
        "TESLA",  "HENRY",  "DEGREE_CELSIUS", "LUMEN",  "LUX",     "BECQUEREL", "GRAY",    "SIEVERT"};
    return std::find(names.begin(), names.end(), name) != names.end();
}

// The unit kinds whose SI name is fixed, and that name.
const std::map<std::string_view, std::string_view>& unit_kinds() {
    static const std::map<std::string_view, std::string_view> kinds{
        {"LENGTH_UNIT", "METRE"}, {"PLANE_ANGLE_UNIT", "RADIAN"}, {"SOLID_ANGLE_UNIT", "STERADIAN"}, {"MASS_UNIT", "GRAM"}};
    return kinds;
}

// Entities whose parameters at these places are lengths (ISO 10303-42): radii, semi-axes, a
// vector's magnitude, an offset. Counted from 0, the name first.
const std::unordered_map<std::string_view, std::vector<std::size_t>>& length_parameters() {
    static const std::unordered_map<std::string_view, std::vector<std::size_t>> table{{"CIRCLE", {2}},
                                                                                      {"ELLIPSE", {2, 3}},
                                                                                      {"CYLINDRICAL_SURFACE", {2}},
                                                                                      {"CONICAL_SURFACE", {2}},
                                                                                      {"SPHERICAL_SURFACE", {2}},
                                                                                      {"TOROIDAL_SURFACE", {2, 3}},
                                                                                      {"DEGENERATE_TOROIDAL_SURFACE", {2, 3}},
                                                                                      {"VECTOR", {2}},
                                                                                      {"OFFSET_SURFACE", {2}},
                                                                                      {"OFFSET_CURVE_3D", {2}}};
    return table;
}

// One record of an instance (the whole of a simple one, one part of a complex one): its name
// and the token index of the '(' that opens its parameters.
struct Record {
    std::string_view name;
    std::size_t open = 0;
};

struct Unit {
    std::string_view kind;         // LENGTH_UNIT ..., or empty
    std::optional<double> factor;  // of an SI unit: the unit in its base (mm for a length)
    long long measure = 0;         // of a conversion-based unit: the measure that defines it
    std::size_t at = 0;
};

struct Measure {
    double value = 0;
    long long unit = 0;
    std::size_t at = 0;
};

class Scanner {
public:
    Scanner(const std::string& text, const std::string& source, const StepBounds& bounds)
        : lexer_(text, source), bounds_(bounds) {}

    StepScan run() {
        Token t = lexer_.next();
        if (t.kind != Kind::Keyword || t.text != "ISO-10303-21") lexer_.fail(t.at, "a STEP file starts with 'ISO-10303-21;'");
        expect(Kind::Semicolon, "';' after ISO-10303-21");
        bool in_data = false, in_header = false, ended = false;
        while (!ended) {
            t = lexer_.next();
            if (t.kind == Kind::End) lexer_.fail(t.at, "the file ends before END-ISO-10303-21;");
            if (t.kind == Kind::Reference) {
                if (!in_data) lexer_.fail(t.at, fmt::format("entity #{} outside a DATA section", t.reference));
                instance(t);
                continue;
            }
            if (t.kind != Kind::Keyword) lexer_.fail(t.at, "expected a section keyword or an entity '#n = ...;'");
            if (t.text == "HEADER" || t.text == "DATA") {
                if (in_header || in_data) lexer_.fail(t.at, fmt::format("{} inside a section (ENDSEC; missing)", t.text));
                in_header = t.text == "HEADER";
                in_data = !in_header;
                Token after = lexer_.next();
                if (after.kind == Kind::Open && in_data) {  // edition 3: DATA('name', (schemas));
                    tokens_.assign({after});
                    collect_until(Kind::Close, 0);
                    after = lexer_.next();
                }
                if (after.kind != Kind::Semicolon) lexer_.fail(after.at, fmt::format("expected ';' after {}", t.text));
            } else if (t.text == "ENDSEC") {
                if (!in_header && !in_data) lexer_.fail(t.at, "ENDSEC outside a section");
                in_header = in_data = false;
                expect(Kind::Semicolon, "';' after ENDSEC");
            } else if (t.text == "END-ISO-10303-21") {
                if (in_header || in_data) lexer_.fail(t.at, "END-ISO-10303-21 inside a section (ENDSEC; missing)");
                ended = true;
            } else if (t.text == "ANCHOR" || t.text == "REFERENCE" || t.text == "SIGNATURE") {
                lexer_.fail(t.at, fmt::format("the {} section (ISO 10303-21 edition 3) is not read", t.text));
            } else if (in_header) {
                // A header entity: NAME(parameters);
                tokens_.assign({t});
                collect_until(Kind::Semicolon, 0);
                tokens_.pop_back();
                simple_or_complex(t, 0);
            } else {
                lexer_.fail(t.at, fmt::format("'{}' outside the header: entities in DATA are '#n = ...;'", std::string(t.text)));
            }
        }
        return finish();
    }

private:
    void expect(Kind kind, const std::string& what) {
        const Token t = lexer_.next();
        if (t.kind != kind) lexer_.fail(t.at, "expected " + what);
    }

    // Reads tokens into tokens_ until `stop` at nesting 0 (after the tokens already there),
    // holding the nesting to its bound.
    void collect_until(Kind stop, int depth) {
        for (std::size_t k = 0; k < tokens_.size(); ++k)
            depth += tokens_[k].kind == Kind::Open ? 1 : tokens_[k].kind == Kind::Close ? -1 : 0;
        while (true) {
            const Token t = lexer_.next();
            if (t.kind == Kind::End) lexer_.fail(tokens_.front().at, "an entity is never ended with ';'");
            if (t.kind == Kind::Open && ++depth > bounds_.max_nesting)
                lexer_.fail(t.at, fmt::format("parameter lists nested more than {} deep", bounds_.max_nesting));
            deepest_ = std::max(deepest_, depth);
            if (t.kind == Kind::Close && --depth < 0) lexer_.fail(t.at, "')' without its '('");
            tokens_.push_back(t);
            if (t.kind == stop && depth == 0) return;
            if (t.kind == Kind::Semicolon) lexer_.fail(t.at, "';' inside an open parameter list");
        }
    }

    void instance(const Token& id) {
        if (++entities_ > bounds_.max_entities) lexer_.fail(id.at, fmt::format("more than {} entities", bounds_.max_entities));
        expect(Kind::Equals, fmt::format("'=' after #{}", id.reference));
        tokens_.clear();
        collect_until(Kind::Semicolon, 0);
        tokens_.pop_back();
        defined_.push_back({id.reference, id.at});
        const std::vector<Record> records = simple_or_complex(id, 1);
        interpret(records, id);
    }

    // Checks an instance's body and returns its records. `numbered` is 0 for a header entity.
    std::vector<Record> simple_or_complex(const Token& head, int numbered) {
        std::vector<Record> records;
        const std::size_t n = tokens_.size();
        if (n >= 2 && tokens_[0].kind == Kind::Keyword && tokens_[1].kind == Kind::Open) {
            records.push_back({tokens_[0].text, 1});
            if (list_end(1) != n)
                lexer_.fail(tokens_[list_end(1) < n ? list_end(1) : n - 1].at, "text after the entity's parameters");
        } else if (numbered && n >= 2 && tokens_[0].kind == Kind::Open) {
            std::size_t k = 1;
            while (k < n && tokens_[k].kind == Kind::Keyword) {
                if (k + 1 >= n || tokens_[k + 1].kind != Kind::Open)
                    lexer_.fail(tokens_[k].at, "a record of a complex entity needs its '(...)'");
                records.push_back({tokens_[k].text, k + 1});
                k = list_end(k + 1);
            }
            if (records.empty() || k != n - 1 || tokens_[k].kind != Kind::Close)
                lexer_.fail(k < n ? tokens_[k].at : head.at, "a complex entity is '(NAME(...) NAME(...) ...)'");
        } else {
            lexer_.fail(n ? tokens_[0].at : head.at, "an entity is NAME(...) or (NAME(...) NAME(...))");
        }
        return records;
    }

    // The index after the ')' that closes the list opened at `open`, checking the list's
    // grammar without recursion: items separated by commas, a keyword only before '('.
    std::size_t list_end(std::size_t open) const {
        enum class Expect { ItemOrClose, Item, CommaOrClose };
        Expect expect = Expect::ItemOrClose;
        int depth = 0;
        for (std::size_t k = open; k < tokens_.size(); ++k) {
            const Token& t = tokens_[k];
            if (k == open) {
                depth = 1;
                continue;
            }
            if (expect == Expect::CommaOrClose) {
                if (t.kind == Kind::Comma) {
                    expect = Expect::Item;
                } else if (t.kind == Kind::Close) {
                    if (--depth == 0) return k + 1;
                } else {
                    lexer_.fail(t.at, "expected ',' or ')' between parameters");
                }
                continue;
            }
            if (t.kind == Kind::Open) {
                ++depth;
                expect = Expect::ItemOrClose;
            } else if (t.kind == Kind::Keyword) {
                if (k + 1 >= tokens_.size() || tokens_[k + 1].kind != Kind::Open)
                    lexer_.fail(t.at, fmt::format("'{}' is not a parameter (a typed value is NAME(value))", std::string(t.text)));
                ++k;
                ++depth;
                expect = Expect::ItemOrClose;
            } else if (t.kind == Kind::Close && expect == Expect::ItemOrClose) {
                if (--depth == 0) return k + 1;
                expect = Expect::CommaOrClose;
            } else if (is_value(t.kind)) {
                expect = Expect::CommaOrClose;
            } else {
                lexer_.fail(t.at, "expected a parameter");
            }
        }
        lexer_.fail(tokens_[open].at, "a parameter list is never closed");
    }

    // The first token of each parameter of the list opened at `open`.
    std::vector<std::size_t> parameters(std::size_t open) const {
        std::vector<std::size_t> out;
        int depth = 0;  // below the record's own list
        bool starts = true;
        for (std::size_t k = open + 1; k < tokens_.size(); ++k) {
            const Kind kind = tokens_[k].kind;
            if (depth == 0) {
                if (kind == Kind::Close) break;
                if (kind == Kind::Comma) {
                    starts = true;
                    continue;
                }
                if (starts) out.push_back(k);
                starts = false;
            }
            if (kind == Kind::Open) ++depth;
            else if (kind == Kind::Close) --depth;
        }
        return out;
    }

    // A number, or a typed number (LENGTH_MEASURE(25.4)), at token k.
    std::optional<double> number_at(std::size_t k) const {
        if (tokens_[k].kind == Kind::Keyword && k + 2 < tokens_.size()) k += 2;
        if (tokens_[k].kind == Kind::Real || tokens_[k].kind == Kind::Integer) return tokens_[k].number;
        return std::nullopt;
    }

    void interpret(const std::vector<Record>& records, const Token& id) {
        for (const Token& t : tokens_) {
            if (t.kind == Kind::Reference) references_.push_back({t.reference, t.at});
            if ((t.kind == Kind::Real || t.kind == Kind::Integer) && std::abs(t.number) > bounds_.max_number)
                lexer_.fail(t.at, fmt::format("#{}: the number {:g} is larger than any a CAD model holds ({:g})", id.reference,
                                              t.number, bounds_.max_number));
        }
        std::string_view unit_kind;
        for (const Record& r : records)
            if (unit_kinds().count(r.name)) unit_kind = r.name;
        for (const Record& r : records) {
            const std::vector<std::size_t> params = parameters(r.open);
            if (r.name == "CARTESIAN_POINT" && params.size() == 2 && tokens_[params[1]].kind == Kind::Open) {
                point(params[1], id);
            } else if (const auto it = length_parameters().find(r.name); it != length_parameters().end()) {
                for (std::size_t index : it->second) {
                    if (index >= params.size()) continue;
                    if (const auto v = number_at(params[index]); v && std::abs(*v) > largest_length_) {
                        largest_length_ = std::abs(*v);
                        largest_length_at_ = tokens_[params[index]].at;
                        largest_length_entity_ = id.reference;
                    }
                }
            } else if (r.name.rfind("CARTESIAN_TRANSFORMATION_OPERATOR", 0) == 0) {
                for (std::size_t k : params) {
                    if (tokens_[k].kind != Kind::Real && tokens_[k].kind != Kind::Integer) continue;
                    const double scale = tokens_[k].number;
                    if (!(scale >= 1 / bounds_.max_scale && scale <= bounds_.max_scale))
                        lexer_.fail(tokens_[k].at,
                                    fmt::format("#{}: a transformation's scale of {:g} (asmplan takes [{:g}, {:g}])",
                                                id.reference, scale, 1 / bounds_.max_scale, bounds_.max_scale));
                }
            } else if (r.name == "GLOBAL_UNIT_ASSIGNED_CONTEXT" && !params.empty() && tokens_[params[0]].kind == Kind::Open) {
                for (std::size_t k = params[0] + 1; k < tokens_.size() && tokens_[k].kind != Kind::Close; ++k)
                    if (tokens_[k].kind == Kind::Reference) assigned_units_.insert(tokens_[k].reference);
            } else if (r.name == "SI_UNIT" && params.size() >= 2) {
                si_unit(params, unit_kind, id);
            } else if (r.name == "CONVERSION_BASED_UNIT" && params.size() == 2 && tokens_[params[1]].kind == Kind::Reference) {
                units_[id.reference] = {unit_kind, std::nullopt, tokens_[params[1]].reference, id.at};
            } else if (r.name.size() >= 17 && r.name.substr(r.name.size() - 17) == "MEASURE_WITH_UNIT" && params.size() == 2 &&
                       tokens_[params[1]].kind == Kind::Reference) {
                const auto value = number_at(params[0]);
                if (!value)
                    lexer_.fail(tokens_[params[0]].at, fmt::format("#{}: a measure's value is not a number", id.reference));
                measures_[id.reference] = {*value, tokens_[params[1]].reference, id.at};
            }
        }
    }

    void point(std::size_t open, const Token& id) {
        std::size_t axis = 0;
        for (std::size_t k = open + 1; k < tokens_.size() && tokens_[k].kind != Kind::Close; ++k) {
            if (tokens_[k].kind == Kind::Comma) continue;
            if (tokens_[k].kind != Kind::Real && tokens_[k].kind != Kind::Integer)
                lexer_.fail(tokens_[k].at, fmt::format("#{}: a point's coordinate is not a number", id.reference));
            if (axis >= 3) lexer_.fail(tokens_[k].at, fmt::format("#{}: a point of more than three coordinates", id.reference));
            const double v = tokens_[k].number;
            low_[axis] = std::min(low_[axis], v);
            high_[axis] = std::max(high_[axis], v);
            if (std::abs(v) > largest_coordinate_) {
                largest_coordinate_ = std::abs(v);
                largest_at_ = tokens_[k].at;
                largest_entity_ = id.reference;
            }
            ++axis;
        }
        points_ = true;
    }

    void si_unit(const std::vector<std::size_t>& params, std::string_view kind, const Token& id) {
        // The last two parameters: a simple SI_UNIT instance has the named unit's dimensions first.
        const Token& prefix = tokens_[params[params.size() - 2]];
        const Token& name = tokens_[params.back()];
        int exponent = 0;
        if (prefix.kind == Kind::Enumeration) {
            const auto e = si_prefix_exponent(prefix.text);
            if (!e)
                lexer_.fail(prefix.at,
                            fmt::format("#{}: .{}. is not an SI prefix (ISO 10303-41)", id.reference, std::string(prefix.text)));
            exponent = *e;
        } else if (prefix.kind != Kind::Unset) {
            lexer_.fail(prefix.at, fmt::format("#{}: an SI unit's prefix is .NAME. or $", id.reference));
        }
        if (name.kind != Kind::Enumeration || !is_si_unit_name(name.text))
            lexer_.fail(name.at, fmt::format("#{}: not an SI unit name (ISO 10303-41)", id.reference));
        if (!kind.empty() && unit_kinds().at(kind) != name.text)
            lexer_.fail(name.at, fmt::format("#{}: a {} in .{}.: it is measured in .{}.", id.reference, std::string(kind),
                                             std::string(name.text), std::string(unit_kinds().at(kind))));
        // A length in mm, anything else in its SI unit.
        const double base = kind == "LENGTH_UNIT" ? 1000.0 : 1.0;
        units_[id.reference] = {kind, base * std::pow(10.0, exponent), 0, id.at};
    }

    // A unit's factor in its base unit, following conversion-based units to an SI one.
    double factor(long long unit_id, const Unit& unit) const {
        long long id = unit_id;
        const Unit* u = &unit;
        double product = 1;
        for (int hops = 0; !u->factor; ++hops) {
            const auto m = measures_.find(u->measure);
            if (m == measures_.end())
                lexer_.fail(u->at,
                            fmt::format("#{}: a conversion-based unit whose #{} is not a measure with a unit", id, u->measure));
            const double value = m->second.value;
            if (!(value > 0) || value < 1 / bounds_.max_scale || value > bounds_.max_scale)
                lexer_.fail(m->second.at,
                            fmt::format("#{}: the conversion factor {:g} of unit #{} (asmplan takes a positive factor in "
                                        "[{:g}, {:g}])",
                                        u->measure, value, id, 1 / bounds_.max_scale, bounds_.max_scale));
            product *= value;
            const auto next = units_.find(m->second.unit);
            if (next == units_.end())
                lexer_.fail(m->second.at, fmt::format("#{}: its unit #{} is not a unit", u->measure, m->second.unit));
            if (hops > 8) lexer_.fail(u->at, fmt::format("#{}: a chain of more than 8 conversion-based units", unit_id));
            if (!unit.kind.empty() && !next->second.kind.empty() && next->second.kind != unit.kind)
                lexer_.fail(m->second.at, fmt::format("#{}: a {} converted from #{}, a {}", unit_id, std::string(unit.kind),
                                                      m->second.unit, std::string(next->second.kind)));
            id = m->second.unit;
            u = &next->second;
        }
        return product * *u->factor;
    }

    StepScan finish() {
        std::sort(defined_.begin(), defined_.end());
        const auto same_entity = [](const auto& a, const auto& b) { return a.first == b.first; };
        if (const auto twice = std::adjacent_find(defined_.begin(), defined_.end(), same_entity); twice != defined_.end())
            lexer_.fail(std::next(twice)->second, fmt::format("entity #{} is defined twice", twice->first));
        std::vector<long long> ids;
        ids.reserve(defined_.size());
        for (const auto& entry : defined_) ids.push_back(entry.first);
        for (const auto& [id, at] : references_)
            if (!std::binary_search(ids.begin(), ids.end(), id))
                lexer_.fail(at, fmt::format("#{} is referred to but not defined", id));
        StepScan out;
        out.entities = entities_;
        out.deepest_nesting = deepest_;
        // The geometry's units are those its contexts assign; a unit that appears only in a
        // derived unit (kg/m^3 of a density) is not one. A file that assigns none: every length unit.
        for (const auto& [id, unit] : units_) {
            const double f = factor(id, unit);
            if (unit.kind == "LENGTH_UNIT" && (assigned_units_.empty() || assigned_units_.count(id)))
                out.length_units_mm.push_back(f);
        }
        std::sort(out.length_units_mm.begin(), out.length_units_mm.end());
        out.length_units_mm.erase(std::unique(out.length_units_mm.begin(), out.length_units_mm.end()), out.length_units_mm.end());
        // Without a declared unit OpenCASCADE takes millimetres. With several, the smallest for
        // the upper bound and the largest for the lower one: a valid file is never refused.
        const double smallest = out.length_units_mm.empty() ? 1.0 : out.length_units_mm.front();
        const double largest = out.length_units_mm.empty() ? 1.0 : out.length_units_mm.back();
        out.largest_coordinate_mm = largest_coordinate_ * smallest;
        if (out.largest_coordinate_mm > bounds_.max_coordinate_mm)
            lexer_.fail(largest_at_,
                        fmt::format("#{}: a point {:g} mm from the origin; asmplan takes models within {:g} mm (is the length "
                                    "unit right?)",
                                    largest_entity_, out.largest_coordinate_mm, bounds_.max_coordinate_mm));
        if (largest_length_ * smallest > bounds_.max_coordinate_mm)
            lexer_.fail(largest_length_at_,
                        fmt::format("#{}: a radius or length of {:g} mm; asmplan takes models within {:g} mm",
                                    largest_length_entity_, largest_length_ * smallest, bounds_.max_coordinate_mm));
        if (points_) {
            for (std::size_t a = 0; a < 3; ++a)
                if (high_[a] >= low_[a]) out.extent_mm = std::max(out.extent_mm, (high_[a] - low_[a]) * largest);
            if (out.extent_mm < bounds_.min_extent_mm)
                lexer_.fail(0, fmt::format("the model spans {:g} mm, less than {:g} mm: is its length unit right?", out.extent_mm,
                                           bounds_.min_extent_mm));
        }
        return out;
    }

    Lexer lexer_;
    const StepBounds& bounds_;
    std::vector<Token> tokens_;
    std::size_t entities_ = 0;
    int deepest_ = 0;
    std::vector<std::pair<long long, std::size_t>> defined_;  // the entity and where it is defined
    std::vector<std::pair<long long, std::size_t>> references_;
    std::map<long long, Unit> units_;
    std::map<long long, Measure> measures_;
    std::set<long long> assigned_units_;
    std::array<double, 3> low_{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::infinity()};
    std::array<double, 3> high_{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity()};
    bool points_ = false;
    double largest_coordinate_ = 0, largest_length_ = 0;
    std::size_t largest_at_ = 0, largest_length_at_ = 0;
    long long largest_entity_ = 0, largest_length_entity_ = 0;
};

}  // namespace

StepScan scan_step_part21(const std::string& text, const std::string& source, const StepBounds& bounds) {
    return Scanner(text, source, bounds).run();
}

}  // namespace asmplan
