// SPDX-License-Identifier: Apache-2.0
// The INFORM writer: Yaskawa Motoman job files (.JBI), after Mishra and Deb 2017 Figure 9.
//
// The main job holds one Cartesian position variable per move, numbered C00000, C00001, ...
// without gaps (///POSTYPE ROBOT, ///RECTAN): the pose of the held tool's centre point in the
// robot's coordinates, as a relative job (///ATTR SC,RW,RJ, ////FRAME ROBOT), each under the
// ///RCONF of the joints asmplan solved for it (robot/yaskawa_type.hpp, the 24 fields of YRC1000
// and DX200). MOVJ with VJ= (% of joint speed) and MOVL with V=
// (mm/s), CALL JOB: for the gripper, fixture, tool-changer and fastening routines (each written
// as its own job of DOUT and TIMER instructions, named after the main job so that every
// product's routines are its own), TIMER for fastening dwells, and the comments
// of Figure 9, wrapped to the controller's 32 characters and reduced to printable ASCII (text
// from the product or the workcell never reaches a program as anything but comment text). A
// rotating fixture is a second control group (///GROUP2 ST1): every move then moves both groups
// (MOVJ C.. VJ=.. +MOVJ EC.. VJ=..), one holding still, so C and EC positions pair one to one
// (as RoboDK's Motoman post writes external axes as a separate unit); the station's positions
// are pulses at the cell's fixture.pulses_per_degree. Positions are grouped under the ///TOOL
// number of the tool held when they are reached (the cell's tool_changer.numbers, else numbered
// in order of first use). With robot.positions "pulse" the robot's positions are the solved
// joint angles in pulses (///POSTYPE PULSE, the controller's pulses per degree of each axis).
// Lines end with CR LF, as the controller expects. The structure is checked by the reader of
// robot/jbi_reader.hpp; it could not be checked on a controller or in MotoSim here.
#include "robot/inform_writer.hpp"
#include "robot/program_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "util/errors.hpp"
#include "robot/yaskawa_type.hpp"

namespace asmplan {

namespace {

class Job {
public:
    void line(const std::string& text) { text_ += text + "\r\n"; }
    std::string text() const { return text_; }

private:
    std::string text_;
};

// A job of Cartesian positions is a relative job in the robot's coordinates (RJ, ////FRAME
// ROBOT), as Yaskawa's offline jobs are written; routine jobs have no positions.
std::string header_instructions(const std::string& date, bool station, bool relative) {
    std::string s = fmt::format("//INST\r\n///DATE {}\r\n", date);
    s += relative ? "///ATTR SC,RW,RJ\r\n////FRAME ROBOT\r\n///GROUP1 RB1\r\n" : "///ATTR SC,RW\r\n///GROUP1 RB1\r\n";
    if (station) s += "///GROUP2 ST1\r\n";
    return s;
}

// A sub-job: pulse or set one output, wait.
std::string routine_job(const std::string& name, const std::string& date, const std::vector<std::string>& body) {
    Job j;
    j.line("/JOB");
    j.line("//NAME " + name);
    j.line("//POS");
    j.line("///NPOS 0,0,0,0,0,0");
    std::string out = j.text() + header_instructions(date, false, false);
    Job b;
    b.line("NOP");
    for (const auto& l : body) b.line(l);
    b.line("END");
    return out + b.text();
}

std::string timer(double s) { return fmt::format("TIMER T={:.2f}", std::clamp(s, 0.01, 655.35)); }

}  // namespace

std::vector<ProgramFile> InformWriter::write(const MotionProgram& program, const Workcell& cell, const std::string& date) const {
    const std::string name = job_name_for(program.name);
    if (!valid_job_name(name))
        throw ValidationError(fmt::format("job name '{}' is not a valid INFORM job name (A-Z, 0-9, _, at most 8)", name));
    check_job_date(date, "date");
    for (const char* routine_name : routine::all)
        if (name == routine_job_name(name, routine_name))
            throw ValidationError(fmt::format("product '{}': its main job {} would have the name of its routine job {}.JBI; "
                                              "rename the product",
                                              printable_ascii(program.name), name, routine_job_name(name, routine_name)));
    // Tool file numbers: the cell's, else the next free one in the order of first use.
    ToolNumbering tools(cell, 63, "INFORM");
    auto number_of = [&](const std::string& tool) { return tools.number(tool); };
    // With the rotating fixture as a second group (///GROUP2 ST1) every move is one of both
    // groups: a robot move holds the station where it is (+MOVJ EC with its current angles),
    // a station move holds the robot at its current position, so C and EC positions pair one
    // to one, as coordinated jobs of two groups are written.
    bool has_station = false;
    for (const Motion& m : program.motions) has_station = has_station || m.kind == Motion::Kind::Station;
    const bool station = program.rotating_fixture && has_station;
    const double pulses = cell.station_pulses_per_degree;
    // V= in the controller's unit.
    const double v_scale = cell.v_unit == "cm/min" ? 6.0 : 1.0;
    struct Position {
        std::string text;
        int tool;
        std::string rconf;  // the manipulator type of a Cartesian position
    };
    std::vector<Position> positions;
    std::vector<std::string> stations, body;
    std::set<std::string> called;
    Pose robot_at = cell.safe_point;
    std::string robot_tool;
    double tilt = 0, roll = 0;
    // Pulse positions: the solved joint angles times the controller's pulses per degree.
    const bool pulse = cell.pulse_positions;
    std::optional<JointAngles> joints_at;
    auto robot_position = [&](const Pose& p, const std::optional<JointAngles>& q, const std::string& tool) {
        const std::string var = fmt::format("C{:05d}", positions.size());
        if (pulse) {
            if (!q || !cell.pulses_per_degree)
                throw ValidationError(fmt::format("{}: robot.positions is 'pulse' but a move has no solved joint angles (robot.arm)",
                                                  cell.source));
            std::string values;
            for (std::size_t k = 0; k < 6; ++k)
                values += fmt::format("{}{}", k ? "," : "", std::lround((*q)[k] * (*cell.pulses_per_degree)[k]));
            positions.push_back({var + "=" + values, number_of(tool), ""});
        } else {
            // The type of the joints asmplan solved, so the controller takes that solution; a cell
            // without an arm has none and leaves the controller the front, upper-arm, flip type.
            const YaskawaType type = q && cell.arm ? yaskawa_type(*cell.arm, *q) : YaskawaType{};
            positions.push_back({fmt::format("{}={:.3f},{:.3f},{:.3f},{:.4f},{:.4f},{:.4f}", var, p.x, p.y, p.z, p.rx, p.ry, p.rz),
                                 number_of(tool), rconf_fields(type)});
        }
        return var;
    };
    auto station_position = [&]() {
        const std::string var = fmt::format("EC{:05d}", stations.size());
        stations.push_back(fmt::format("{}={},{}", var, std::lround(tilt * pulses), std::lround(roll * pulses)));
        return var;
    };
    for (const Motion& m : program.motions) {
        switch (m.kind) {
            case Motion::Kind::Comment:
                for (const auto& line : wrap_comment(m.text, inform_comment_width)) body.push_back("'" + line);
                break;
            case Motion::Kind::MoveJoint:
            case Motion::Kind::MoveLinear: {
                const std::string var = robot_position(m.target, m.joints, m.tool);
                robot_at = m.target;
                joints_at = m.joints;
                robot_tool = m.tool;
                std::string line = m.kind == Motion::Kind::MoveJoint ? fmt::format("MOVJ {} VJ={:.2f}", var, m.speed)
                                                                     : fmt::format("MOVL {} V={:.1f}", var, std::min(9999.9, m.speed * v_scale));
                if (station) line += fmt::format(" +MOVJ {} VJ={:.2f}", station_position(), cell.vj_percent);
                body.push_back(line);
                break;
            }
            case Motion::Kind::Call:
                body.push_back("CALL JOB:" + routine_job_name(name, m.text));
                called.insert(m.text);
                break;
            case Motion::Kind::Timer: body.push_back(timer(m.seconds)); break;
            case Motion::Kind::Station: {
                tilt = m.tilt;
                roll = m.roll;
                if (station) {
                    const std::string var = robot_position(robot_at, joints_at, robot_tool);
                    body.push_back(fmt::format("MOVJ {} VJ={:.2f} +MOVJ {} VJ={:.2f}", var, m.speed, station_position(), m.speed));
                }
                break;
            }
        }
    }
    Job main;
    main.line("/JOB");
    main.line("//NAME " + name);
    main.line("//POS");
    main.line(fmt::format("///NPOS {},0,{},0,0,0", positions.size(), stations.size()));
    // Each run of positions taught with one tool is headed by its ///TOOL number.
    for (std::size_t k = 0; k < positions.size(); ++k) {
        if (k == 0 || positions[k].tool != positions[k - 1].tool) main.line(fmt::format("///TOOL {}", positions[k].tool));
        if (k == 0 && pulse) {
            main.line("///POSTYPE PULSE");
            main.line("///PULSE");
        } else if (k == 0) {
            main.line("///POSTYPE ROBOT");
            main.line("///RECTAN");
        }
        if (!pulse && (k == 0 || positions[k].rconf != positions[k - 1].rconf)) main.line("///RCONF " + positions[k].rconf);
        main.line(positions[k].text);
    }
    if (!stations.empty()) {
        main.line("///POSTYPE PULSE");
        main.line("///PULSE");
        for (const auto& p : stations) main.line(p);
    }
    std::string text = main.text() + header_instructions(date, station, !pulse && !positions.empty());
    Job instructions;
    instructions.line("NOP");
    for (const auto& l : body) instructions.line(l);
    instructions.line("END");
    text += instructions.text();

    std::vector<ProgramFile> files{{name + ".JBI", text}};
    const auto routines = routine_steps(cell);
    for (const auto& job : called) {
        const std::string job_name = routine_job_name(name, job);
        std::vector<std::string> body_lines;
        for (const RoutineStep& step : routines.at(job))
            body_lines.push_back(step.signal ? fmt::format("DOUT OT#({}) {}", step.signal, step.on ? "ON" : "OFF") : timer(step.seconds));
        files.push_back({job_name + ".JBI", routine_job(job_name, date, body_lines)});
    }
    return files;
}

}  // namespace asmplan
