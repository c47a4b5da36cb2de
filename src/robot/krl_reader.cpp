// SPDX-License-Identifier: Apache-2.0
#include "robot/krl_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <regex>
#include <set>

#include "util/file.hpp"
#include "util/errors.hpp"
#include "robot/krl_writer.hpp"

namespace asmplan {

namespace {

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

// CR LF lines of printable ASCII, bounded before any pattern sees them (std::regex recurses per
// character).
std::vector<std::string> crlf_lines(const std::string& text, const std::string& source) {
    auto fail = [&](std::size_t line, const std::string& what) { throw ValidationError(fmt::format("{}:{}: {}", source, line, what)); };
    std::vector<std::string> lines;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t end = text.find('\n', at);
        if (end == std::string::npos) fail(lines.size() + 1, "the last line has no CR LF");
        if (end == at || text[end - 1] != '\r') fail(lines.size() + 1, "a line ends in LF without CR");
        std::string l = text.substr(at, end - 1 - at);
        if (l.size() > 300) fail(lines.size() + 1, fmt::format("a line of {} characters; asmplan writes at most 300", l.size()));
        for (unsigned char c : l)
            if (c < 0x20 || c > 0x7e) fail(lines.size() + 1, fmt::format("byte {:#04x} is not printable ASCII", c));
        lines.push_back(std::move(l));
        at = end + 1;
    }
    return lines;
}

const std::string number = R"(-?[0-9]+(?:\.[0-9]+)?)";

// The .dat: its points by name.
std::map<std::string, KrlPoint> read_dat(const std::string& text, const std::string& source, const std::string& module) {
    auto fail = [&](std::size_t line, const std::string& what) { throw ValidationError(fmt::format("{}:{}: {}", source, line, what)); };
    const std::vector<std::string> lines = crlf_lines(text, source);
    if (lines.size() < 4) fail(1, "not a KRL data list: it needs &ACCESS, &REL, DEFDAT and ENDDAT");
    if (lines[0] != "&ACCESS RVP") fail(1, "expected '&ACCESS RVP'");
    if (!std::regex_match(lines[1], std::regex("&REL [0-9]{1,6}"))) fail(2, "expected '&REL n'");
    if (upper(lines[2]) != upper("DEFDAT " + module))
        fail(3, fmt::format("expected 'DEFDAT {}': a data list has the name of its module", module));
    const std::string e6 = ",E1 (" + number + "),E2 (" + number + "),E3 (" + number + "),E4 (" + number + "),E5 (" + number + "),E6 (" + number + ")";
    const std::regex axis("DECL E6AXIS (XP[0-9]{1,6})=\\{A1 (" + number + "),A2 (" + number + "),A3 (" + number + "),A4 (" + number + "),A5 (" +
                          number + "),A6 (" + number + ")" + e6 + "\\}");
    const std::regex pos("DECL E6POS (XP[0-9]{1,6})=\\{X (" + number + "),Y (" + number + "),Z (" + number + "),A (" + number + "),B (" + number +
                         "),C (" + number + "),S ([0-9]{1,2}),T ([0-9]{1,2})" + e6 + "\\}");
    const std::regex fdat("DECL FDAT (FP[0-9]{1,6})=\\{TOOL_NO ([0-9]{1,2}),BASE_NO ([0-9]{1,2}),IPO_FRAME #(BASE|TCP)\\}");
    const std::regex pdat("DECL PDAT PPDAT[0-9]{1,4}=\\{VEL (" + number + "),ACC (" + number + "),APO_DIST (" + number + ")\\}");
    const std::regex ldat("DECL LDAT LCPDAT[0-9]{1,4}=\\{VEL (" + number + "),ACC (" + number + "),APO_DIST (" + number + "),APO_FAC (" + number +
                          "),ORI_TYP #(VAR|CONSTANT|JOINT)\\}");
    std::map<std::string, KrlPoint> points;
    std::set<std::string> frames;
    std::smatch m;
    auto range = [&](std::size_t line, double v, double low, double high, const std::string& what) {
        if (!(v >= low && v <= high)) fail(line, fmt::format("{} {} is outside [{}, {}]", what, v, low, high));
    };
    bool ended = false;
    for (std::size_t k = 3; k < lines.size(); ++k) {
        const std::size_t n = k + 1;
        const std::string& l = lines[k];
        if (ended) fail(n, "nothing follows ENDDAT");
        if (l == "ENDDAT") {
            ended = true;
            continue;
        }
        if (l.rfind("; ", 0) == 0) continue;
        const bool is_axis = std::regex_match(l, m, axis);
        if (is_axis || std::regex_match(l, m, pos)) {
            const std::string id = m[1];
            if (points.count(id)) fail(n, fmt::format("point {} is declared twice", id));
            KrlPoint p;
            p.axis = is_axis;
            for (std::size_t c = 0; c < 6; ++c) p.values[c] = std::stod(m[static_cast<int>(c) + 2]);
            const int e_at = is_axis ? 8 : 10;
            for (std::size_t c = 0; c < 6; ++c) p.external[c] = std::stod(m[e_at + static_cast<int>(c)]);
            if (is_axis) {
                for (std::size_t c = 0; c < 6; ++c) range(n, p.values[c], -360, 360, fmt::format("A{} (deg)", c + 1));
            } else {
                for (std::size_t c = 0; c < 3; ++c) range(n, p.values[c], -1e5, 1e5, "a coordinate (mm)");
                for (std::size_t c = 3; c < 6; ++c) range(n, p.values[c], -180, 180, "an angle A, B or C (deg)");
                p.status = std::stoi(m[8]);
                p.turn = std::stoi(m[9]);
                range(n, p.status, 0, 7, "Status S");
                range(n, p.turn, 0, 63, "Turn T");
            }
            points[id] = p;
            continue;
        }
        if (std::regex_match(l, m, fdat)) {
            const std::string point = "X" + m[1].str().substr(1);
            if (!points.count(point)) fail(n, fmt::format("{} belongs to no point declared before it ({})", m[1].str(), point));
            if (!frames.insert(m[1]).second) fail(n, fmt::format("{} is declared twice", m[1].str()));
            range(n, std::stoi(m[2]), 0, 16, "TOOL_NO (a KR C4 has tools 1-16)");
            range(n, std::stoi(m[3]), 0, 32, "BASE_NO (a KR C4 has bases 1-32)");
            points[point].tool = std::stoi(m[2]);
            continue;
        }
        if (std::regex_match(l, m, pdat)) {
            range(n, std::stod(m[1]), 1, 100, "PDAT VEL (%)");
            range(n, std::stod(m[2]), 1, 100, "PDAT ACC (%)");
            continue;
        }
        if (std::regex_match(l, m, ldat)) {
            range(n, std::stod(m[1]), 0.001, 2, "LDAT VEL (m/s)");
            range(n, std::stod(m[2]), 1, 100, "LDAT ACC (%)");
            continue;
        }
        fail(n, fmt::format("'{}' is not a declaration asmplan writes", l));
    }
    if (!ended) fail(lines.size(), "the data list has no ENDDAT");
    for (const auto& [id, p] : points)
        if (!frames.count("F" + id.substr(1))) fail(lines.size(), fmt::format("point {} has no FDAT F{}", id, id.substr(1)));
    return points;
}

}  // namespace

KrlModule read_krl(const std::string& text, const std::string& source, const std::string& dat, const std::string& dat_source) {
    auto fail = [&](int line, const std::string& what) -> void { throw ValidationError(fmt::format("{}:{}: {}", source, line, what)); };
    const std::vector<std::string> lines = crlf_lines(text, source);
    if (lines.size() < 3) fail(1, "not a KRL module: it needs &ACCESS, &REL and DEF");
    if (lines[0] != "&ACCESS RVP") fail(1, "expected '&ACCESS RVP'");
    if (!std::regex_match(lines[1], std::regex("&REL [0-9]{1,6}"))) fail(2, "expected '&REL n'");

    const std::regex def("DEF ([A-Za-z][A-Za-z0-9_]{0,23})\\( \\)");
    const std::regex motion("(PTP|LIN) (XP[0-9]{1,6})");
    const std::regex vel_ptp("BAS\\(#VEL_PTP, (" + number + ")\\)");
    const std::regex vel_cp("\\$VEL\\.CP = (" + number + ")");
    const std::regex tool("\\$TOOL = (?:\\$NULLFRAME|\\{X (" + number + "), Y (" + number + "), Z (" + number + "), A (" + number +
                          "), B (" + number + "), C (" + number + ")\\})");
    const std::regex load("\\$LOAD\\.M = (" + number + ")");
    const std::regex out("\\$OUT\\[([0-9]{1,5})\\] = (TRUE|FALSE)");
    const std::regex wait("WAIT SEC (" + number + ")");
    const std::regex call("([A-Za-z][A-Za-z0-9_]{0,23})\\( \\)");
    KrlModule module;
    std::smatch m;
    bool in_def = false, initialised = false, main_done = false;
    std::vector<std::pair<std::string, int>> calls;
    std::set<std::string> defined;  // subprograms, upper case: KRL names are not case-sensitive
    std::vector<std::pair<std::string, int>> moves;
    for (std::size_t k = 2; k < lines.size(); ++k) {
        const int n = static_cast<int>(k) + 1;
        const std::string& l = lines[k];
        if (l == krl_ini_fold[0]) {
            if (main_done || !in_def || initialised || module.ptp + module.lin > 0) fail(n, "the INI fold belongs at the start of the main program");
            for (std::size_t f = 0; f < std::size(krl_ini_fold); ++f)
                if (k + f >= lines.size() || lines[k + f] != krl_ini_fold[f])
                    fail(n + static_cast<int>(f), fmt::format("the INI fold differs from KUKA's template: expected '{}'", krl_ini_fold[f]));
            k += std::size(krl_ini_fold) - 1;
            initialised = true;
            continue;
        }
        if (l.empty() || l[0] == ';') {
            if (l.rfind("; ", 0) == 0 || l.empty()) continue;
            fail(n, fmt::format("'{}' is not a comment asmplan writes ('; text' or the INI fold)", l));
        }
        if (std::regex_match(l, m, def)) {
            if (in_def) fail(n, "DEF inside another DEF: END is missing");
            in_def = true;
            if (!main_done && module.name.empty()) {
                module.name = m[1];
                const std::string stem = std::filesystem::path(source).stem().string();
                if (upper(stem) != upper(module.name))
                    fail(n, fmt::format("DEF {} differs from the file's name {}: the controller runs a module by its name",
                                        module.name, stem));
            } else {
                const std::string sub = m[1];
                if (!defined.insert(upper(sub)).second) fail(n, fmt::format("subprogram {} is defined twice", sub));
                if (upper(sub) == upper(module.name)) fail(n, fmt::format("subprogram {} has the module's name", sub));
                module.subprograms.push_back(sub);
            }
            continue;
        }
        if (!in_def) fail(n, fmt::format("'{}' outside DEF ... END", l));
        if (l == "END") {
            in_def = false;
            main_done = true;
            continue;
        }
        auto range = [&](double v, double low, double high, const char* what) {
            if (!(v >= low && v <= high)) fail(n, fmt::format("{} {} is outside [{}, {}]", what, v, low, high));
        };
        if (std::regex_match(l, m, motion)) {
            if (!initialised) fail(n, "a motion before the INI fold");
            if (main_done) fail(n, "a motion in a subprogram: asmplan's routines only switch outputs and wait");
            moves.emplace_back(m[2], n);
            module.motions.push_back(m[2]);
            (m[1] == "PTP" ? module.ptp : module.lin)++;
            continue;
        }
        if (std::regex_match(l, m, vel_ptp)) { range(std::stod(m[1]), 1, 100, "PTP speed (%)"); continue; }
        if (std::regex_match(l, m, vel_cp)) { range(std::stod(m[1]), 0.001, 2, "path speed $VEL.CP (m/s)"); continue; }
        if (l == "$BASE = $NULLFRAME") continue;
        if (std::regex_match(l, m, tool)) {
            std::array<double, 6> frame{};
            if (m[1].matched) {
                for (std::size_t c = 0; c < 6; ++c) frame[c] = std::stod(m[static_cast<int>(c) + 1]);
                for (std::size_t c = 0; c < 3; ++c) range(frame[c], -5000, 5000, "a tool offset (mm)");
                for (std::size_t c = 3; c < 6; ++c) range(frame[c], -180, 180, "a tool angle A, B or C (deg)");
            }
            module.tools.push_back(frame);
            continue;
        }
        if (std::regex_match(l, m, load)) {
            range(std::stod(m[1]), 0, 1000, "a load mass $LOAD.M (kg)");
            continue;
        }
        if (std::regex_match(l, m, out)) {
            const int o = std::stoi(m[1]);
            if (o < 1 || o > 4096) fail(n, fmt::format("$OUT[{}]: a KR C4 has outputs 1-4096", o));
            module.outputs.insert(o);
            continue;
        }
        if (std::regex_match(l, m, wait)) { range(std::stod(m[1]), 0, 3600, "WAIT SEC"); continue; }
        if (std::regex_match(l, m, call)) {
            // asmplan's routines call nothing, so no call can recurse.
            if (main_done) fail(n, fmt::format("a call of {}( ) in a subprogram: asmplan's routines only switch outputs and wait", m[1].str()));
            calls.emplace_back(m[1], n);
            module.calls.push_back(m[1]);
            continue;
        }
        fail(n, fmt::format("'{}' is not a statement asmplan writes", l));
    }
    if (in_def || !main_done) fail(static_cast<int>(lines.size()), "the module has no END");
    if (module.name.empty()) fail(3, "no DEF");
    for (const auto& [name, line] : calls)
        if (!defined.count(upper(name))) fail(line, fmt::format("calls {}( ), which the module does not define", name));
    module.points = read_dat(dat, dat_source, module.name);
    std::set<std::string> used;
    for (std::size_t k = 0; k < moves.size(); ++k) {
        const auto& [point, line] = moves[k];
        const auto it = module.points.find(point);
        if (it == module.points.end()) fail(line, fmt::format("{} is not declared in {}", point, dat_source));
        if (k == 0 && (lines[static_cast<std::size_t>(line) - 1].rfind("PTP", 0) != 0 || !it->second.axis))
            fail(line, "the first motion must be a PTP to an axis point (E6AXIS): it is the BCO run that brings the arm onto the "
                       "program's path in the configuration it was planned in");
        if (lines[static_cast<std::size_t>(line) - 1].rfind("LIN", 0) == 0 && it->second.axis)
            fail(line, fmt::format("LIN to the axis point {}: a straight move goes to a Cartesian point", point));
        used.insert(point);
    }
    for (const auto& [id, p] : module.points) {
        if (!used.count(id)) throw ValidationError(fmt::format("{}: point {} is declared but no motion of {} goes to it", dat_source, id, source));
        for (std::size_t e = 0; e < 6; ++e)
            if (p.external[e] != 0) module.external_axes = std::max(module.external_axes, static_cast<int>(e) + 1);
    }
    return module;
}

KrlModule read_krl_file(const std::string& path) {
    const std::filesystem::path src(path);
    std::filesystem::path dat = src;
    dat.replace_extension(src.extension() == ".SRC" ? ".DAT" : ".dat");
    if (!std::filesystem::exists(dat))
        throw ValidationError(fmt::format("{}: its data list {} is missing: a KRL module is loaded with its .dat", path, dat.string()));
    return read_krl(read_text_file(path), path, read_text_file(dat.string()), dat.string());
}

}  // namespace asmplan
