// SPDX-License-Identifier: Apache-2.0
#include "robot/program_writer.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <map>
#include <regex>

#include "util/errors.hpp"
#include "robot/inform_writer.hpp"
#include "robot/krl_writer.hpp"
#include "robot/program_text.hpp"
#include "robot/urscript_writer.hpp"
#include "util/suggest.hpp"

namespace asmplan {

const std::vector<DialectInfo>& program_dialects() {
    static const std::vector<DialectInfo> table{
        {"inform", "Yaskawa Motoman INFORM (.JBI jobs)", [] { return std::unique_ptr<ProgramWriter>(new InformWriter); }},
        {"urscript", "Universal Robots URScript (.script)", [] { return std::unique_ptr<ProgramWriter>(new UrScriptWriter); }},
        {"krl", "KUKA Robot Language (.src)", [] { return std::unique_ptr<ProgramWriter>(new KrlWriter); }},
    };
    return table;
}

std::unique_ptr<ProgramWriter> make_program_writer(const std::string& dialect) {
    std::string ids;
    std::vector<std::string> names;
    for (const auto& d : program_dialects()) {
        if (d.id == dialect) return d.factory();
        ids += (ids.empty() ? "" : ", ") + d.id;
        names.push_back(d.id);
    }
    throw UsageError(fmt::format("unknown dialect '{}'{} (dialects: {})", dialect, did_you_mean(dialect, names), ids));
}

std::string program_dialect_for(const Workcell& cell, const std::string& requested) {
    if (!requested.empty()) make_program_writer(requested);  // an unknown one is a usage error
    if (!cell.arm) return requested.empty() ? "inform" : requested;
    const RobotArm& arm = *cell.arm;
    if (arm.dialects.empty())
        throw ValidationError(fmt::format("{}: the robot file names no dialect its controller ({}) reads (dialects)", arm.source,
                                          arm.controller));
    if (requested.empty()) return arm.dialects.front();
    for (const std::string& d : arm.dialects)
        if (d == requested) return requested;
    std::string accepted;
    for (const std::string& d : arm.dialects) accepted += (accepted.empty() ? "" : ", ") + d;
    throw ValidationError(fmt::format("{}: the cell's arm is the {} (robot.arm '{}', controller {}), which reads {}; a {} program "
                                      "would carry another controller's joint targets, tool data and conventions",
                                      cell.source, arm.name, cell.arm_ref, arm.controller, accepted, requested));
}

std::map<std::string, std::vector<RoutineStep>> routine_steps(const Workcell& c) {
    auto out = [](int signal, bool on) { return RoutineStep{signal, on, 0}; };
    auto wait = [](double seconds) { return RoutineStep{0, false, seconds}; };
    return {
        // A part starts with the process tools' drives off; the gripper's valves are left
        // alone, as the tool on the flange may not be a gripper.
        {routine::init, {out(c.fasten_signal, false), out(c.rivet_signal, false)}},
        {routine::open_gripper, {out(c.gripper_close_signal, false), out(c.gripper_open_signal, true), wait(c.gripper_s)}},
        {routine::close_gripper, {out(c.gripper_open_signal, false), out(c.gripper_close_signal, true), wait(c.gripper_s)}},
        {routine::open_fixture, {out(c.fixture_close_signal, false), out(c.fixture_open_signal, true), wait(c.fixture_s)}},
        {routine::close_fixture, {out(c.fixture_open_signal, false), out(c.fixture_close_signal, true), wait(c.fixture_s)}},
        {routine::pick_tool, {out(c.tool_lock_signal, true), wait(c.tool_lock_s)}},
        {routine::release_tool, {out(c.tool_lock_signal, false), wait(c.tool_lock_s)}},
        {routine::fasten, {out(c.fasten_signal, true), wait(c.screw_s), out(c.fasten_signal, false)}},
        {routine::rivet, {out(c.rivet_signal, true), wait(c.rivet_s), out(c.rivet_signal, false)}},
    };
}

std::vector<OutputSignal> output_signals(const Workcell& c) {
    return {{"gripper.open_signal", c.gripper_open_signal},   {"gripper.close_signal", c.gripper_close_signal},
            {"fixture.open_signal", c.fixture_open_signal},   {"fixture.close_signal", c.fixture_close_signal},
            {"tool_changer.lock_signal", c.tool_lock_signal}, {"process.fasten_signal", c.fasten_signal},
            {"process.rivet_signal", c.rivet_signal}};
}

ToolNumbering::ToolNumbering(const Workcell& cell, int highest, std::string dialect)
    : numbers_(cell.tool_numbers), highest_(highest), dialect_(std::move(dialect)) {
    for (const auto& [tool, n] : numbers_) {
        taken_.insert(n);
        if (n > highest_)
            throw ValidationError(fmt::format("{}: tool_changer.numbers.{}: tool number {}; {} has tool numbers 1-{}", cell.source,
                                              printable_ascii(tool), n, dialect_, highest_));
    }
}

int ToolNumbering::number(const std::string& tool) {
    if (tool.empty()) return 0;
    const auto it = numbers_.find(tool);
    if (it != numbers_.end()) return it->second;
    int n = 1;
    while (taken_.count(n)) ++n;
    if (n > highest_) throw ValidationError(fmt::format("tool '{}': {} has tool numbers 1-{} only", printable_ascii(tool), dialect_, highest_));
    taken_.insert(n);
    return numbers_[tool] = n;
}

std::uint32_t name_hash(const std::string& name) {
    std::uint32_t hash = 2166136261u;
    for (unsigned char c : name) hash = (hash ^ c) * 16777619u;
    return hash;
}

bool valid_job_name(const std::string& name) {
    static const std::regex job_name("[A-Z0-9_]{1,8}");
    return std::regex_match(name, job_name);
}

std::string job_name_for(const std::string& product) {
    std::string name;
    for (char c : product) {
        if (c == '_' || c == '-' || c == ' ') {
            if (name.size() >= 4) break;  // a long enough first word: "punching_machine" -> PUNCHING
            name += '_';
            continue;
        }
        if (std::isalnum(static_cast<unsigned char>(c))) name += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) name.insert(name.begin(), 'J');
    if (name.size() > 8) {
        // Cutting a name would let two products share a job name ("cnt100000" and
        // "cnt1000000"): a cut name ends in four hex digits of a hash of the whole name.
        const std::uint32_t hash = name_hash(product);
        name = name.substr(0, 4) + fmt::format("{:04X}", (hash ^ (hash >> 16)) & 0xffffu);
    }
    while (!name.empty() && name.back() == '_') name.pop_back();
    return name;
}

std::string routine_job_name(const std::string& main_job, const std::string& routine) {
    static const std::map<std::string, std::string> codes{
        {routine::init, "INI"},         {routine::open_gripper, "OGR"}, {routine::close_gripper, "CGR"},
        {routine::open_fixture, "OFX"}, {routine::close_fixture, "CFX"}, {routine::pick_tool, "TPK"},
        {routine::release_tool, "TRL"}, {routine::fasten, "FST"},       {routine::rivet, "RVT"}};
    const auto code = codes.find(routine);
    if (code == codes.end()) throw ValidationError(fmt::format("no job code for routine '{}'", routine));
    std::string prefix = main_job;
    if (prefix.size() > 5) {
        const std::uint32_t hash = name_hash(main_job);
        prefix = prefix.substr(0, 3) + fmt::format("{:02X}", (hash ^ (hash >> 8) ^ (hash >> 16) ^ (hash >> 24)) & 0xffu);
    }
    return prefix + code->second;
}

}  // namespace asmplan
