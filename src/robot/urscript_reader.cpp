// SPDX-License-Identifier: Apache-2.0
#include "robot/urscript_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
#include <set>

#include "util/file.hpp"
#include "util/errors.hpp"

namespace asmplan {

UrScriptProgram read_urscript(const std::string& text, const std::string& source) {
    auto fail = [&](std::size_t line, const std::string& what) -> void {
        throw ValidationError(fmt::format("{}:{}: {}", source, line, what));
    };
    std::vector<std::string> lines;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t end = text.find('\n', at);
        if (end == std::string::npos) fail(lines.size() + 1, "the last line has no line end");
        std::string l = text.substr(at, end - at);
        if (!l.empty() && l.back() == '\r') fail(lines.size() + 1, "a line ends in CR LF; URScript lines end in LF");
        // Bounded before any pattern sees it (std::regex recurses per character).
        if (l.size() > 300) fail(lines.size() + 1, fmt::format("a line of {} characters; asmplan writes at most 300", l.size()));
        for (unsigned char c : l)
            if (c < 0x20 || c > 0x7e) fail(lines.size() + 1, fmt::format("byte {:#04x} is not printable ASCII", c));
        lines.push_back(std::move(l));
        at = end + 1;
    }
    if (lines.size() < 4) fail(1, "not a URScript program: it needs a comment, def NAME():, end and the call NAME()");
    if (lines[0].rfind("# ", 0) != 0) fail(1, "expected the comment that says what wrote the program");

    const std::string number = R"(-?[0-9]+(?:\.[0-9]+)?)";
    const std::string six = number + ", " + number + ", " + number + ", " + number + ", " + number + ", " + number;
    const std::regex def("def ([A-Za-z_][A-Za-z0-9_]{0,63})\\(\\):");
    const std::regex local_def("  def ([A-Za-z_][A-Za-z0-9_]{0,63})\\((tilt, roll, seconds)?\\):");
    const std::regex movej("  movej\\((\\[(" + six + ")\\]|p\\[(" + six + ")\\]), a=(" + number + "), v=(" + number + ")\\)");
    const std::regex movel("  movel\\(p\\[(" + six + ")\\], a=(" + number + "), v=(" + number + ")\\)");
    const std::regex digital("    set_standard_digital_out\\(([0-9]{1,2}), (True|False)\\)");
    const std::regex sleep_in_function("    sleep\\((" + number + "|seconds)\\)");
    const std::regex sleep_main("  sleep\\((" + number + ")\\)");
    const std::regex tcp("  set_tcp\\(p\\[(" + six + ")\\]\\)");
    const std::regex payload("  (set_target_payload|set_payload)\\((" + number + "), \\[(" + number + "), (" + number + "), (" + number + ")\\]\\)");
    const std::regex float_register("    write_output_float_register\\(([0-9]{1,2}), (tilt|roll)\\)");
    const std::regex turn("  turn_fixture\\((" + number + "), (" + number + "), (" + number + ")\\)");
    const std::regex call("  ([A-Za-z_][A-Za-z0-9_]{0,63})\\(\\)");
    UrScriptProgram program;
    std::smatch m;
    if (!std::regex_match(lines[1], m, def)) fail(2, "expected 'def NAME():'");
    program.name = m[1];
    const std::string stem = std::filesystem::path(source).stem().string();
    if (program.name != stem) fail(2, fmt::format("program '{}' differs from the file's name '{}'", program.name, stem));
    auto numbers = [](const std::string& list) {
        std::vector<double> out;
        static const std::regex n(R"(-?[0-9]+(?:\.[0-9]+)?)");
        for (auto it = std::sregex_iterator(list.begin(), list.end(), n); it != std::sregex_iterator(); ++it) out.push_back(std::stod(it->str()));
        return out;
    };
    auto range = [&](std::size_t line, double v, double low, double high, const std::string& what, bool open_low = false) {
        if (!(v <= high && (open_low ? v > low : v >= low)))
            fail(line, fmt::format("{} {} is outside {}{}, {}]", what, v, open_low ? "(" : "[", low, high));
    };
    bool in_function = false, moved = false, ended = false;
    std::set<std::string> defined;
    std::string function;
    for (std::size_t k = 2; k < lines.size(); ++k) {
        const std::size_t n = k + 1;
        const std::string& l = lines[k];
        if (ended) {
            if (l != program.name + "()") fail(n, fmt::format("after the program's end, only its call {}() ", program.name));
            if (k + 1 != lines.size()) fail(n + 1, "nothing follows the program's call");
            return program;
        }
        if (in_function) {
            if (l == "  end") {
                in_function = false;
                continue;
            }
            if (std::regex_match(l, m, digital)) {
                const int o = std::stoi(m[1]);
                if (o > 7) fail(n, fmt::format("standard digital output {}: the controller has 0-7", o));
                program.outputs.insert(o);
                continue;
            }
            if (std::regex_match(l, m, sleep_in_function)) {
                if (m[1] != "seconds") range(n, std::stod(m[1]), 0, 3600, "sleep (s)", true);
                continue;
            }
            if (std::regex_match(l, m, float_register)) {
                range(n, std::stoi(m[1]), 0, 23, "output float register");
                continue;
            }
            fail(n, fmt::format("'{}' is not a statement asmplan writes in function {}", l, function));
        }
        if (l == "end") {
            ended = true;
            continue;
        }
        if (l.rfind("  #", 0) == 0) continue;
        if (std::regex_match(l, m, local_def)) {
            if (moved) fail(n, "functions are defined before the program moves");
            function = m[1];
            if (!defined.insert(function).second) fail(n, fmt::format("function {} is defined twice", function));
            program.functions.push_back(function);
            in_function = true;
            continue;
        }
        if (std::regex_match(l, m, movej)) {
            moved = true;
            ++program.movej;
            const bool joints = m[2].matched;
            const std::vector<double> v = numbers(joints ? m[2].str() : m[3].str());
            if (joints) {
                ++program.joint_targets;
                for (double q : v) range(n, q, -2 * M_PI, 2 * M_PI, "a joint angle (rad)");
            } else {
                for (std::size_t c = 0; c < 3; ++c) range(n, v[c], -5, 5, "a coordinate (m)");
                range(n, std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]), 0, M_PI + 1e-6, "a rotation vector's angle (rad)");
            }
            range(n, std::stod(m[4]), 0, 40, "joint acceleration a (rad/s^2)", true);
            range(n, std::stod(m[5]), 0, M_PI + 1e-6, "joint speed v (rad/s)", true);
            continue;
        }
        if (std::regex_match(l, m, movel)) {
            moved = true;
            ++program.movel;
            const std::vector<double> v = numbers(m[1]);
            for (std::size_t c = 0; c < 3; ++c) range(n, v[c], -5, 5, "a coordinate (m)");
            range(n, std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]), 0, M_PI + 1e-6, "a rotation vector's angle (rad)");
            range(n, std::stod(m[2]), 0, 15, "tool acceleration a (m/s^2)", true);
            range(n, std::stod(m[3]), 0, 3, "tool speed v (m/s)", true);
            continue;
        }
        if (std::regex_match(l, m, tcp)) {
            const std::vector<double> v = numbers(m[1]);
            for (std::size_t c = 0; c < 3; ++c) range(n, v[c], -1, 1, "a TCP offset (m)");
            range(n, std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]), 0, M_PI + 1e-6, "a TCP rotation vector's angle (rad)");
            ++program.tcp_sets;
            continue;
        }
        if (std::regex_match(l, m, payload)) {
            range(n, std::stod(m[2]), 0, 35, "a payload (kg)");
            for (int c = 3; c <= 5; ++c) range(n, std::stod(m[c]), -1, 1, "a payload's centre of gravity (m)");
            ++program.payload_sets;
            continue;
        }
        if (std::regex_match(l, m, sleep_main)) {
            range(n, std::stod(m[1]), 0, 3600, "sleep (s)", true);
            continue;
        }
        if (std::regex_match(l, m, turn)) {
            if (!defined.count("turn_fixture")) fail(n, "calls turn_fixture, which the program does not define");
            range(n, std::stod(m[3]), 0, 3600, "a positioner turn (s)");
            continue;
        }
        if (std::regex_match(l, m, call)) {
            if (!defined.count(m[1].str())) fail(n, fmt::format("calls {}(), which the program does not define before it", m[1].str()));
            continue;
        }
        fail(n, fmt::format("'{}' is not a statement asmplan writes", l));
    }
    fail(lines.size(), ended ? fmt::format("the program is not called after its end ({}())", program.name) : "the program has no end");
    return program;
}

UrScriptProgram read_urscript_file(const std::string& path) { return read_urscript(read_text_file(path), path); }

}  // namespace asmplan
