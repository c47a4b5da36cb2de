// SPDX-License-Identifier: Apache-2.0
// The KRL writer: the motion program as a KUKA KR C4 module (KSS 8), NAME.src with its NAME.dat.
//
// The module follows what KUKA's own template (vorgabe.src) and RoboDK's KUKA post processor
// write: the &ACCESS/&REL header, DEF NAME( ), the INI fold as the template has it (BASISTECH
// INI with the stop-message interrupt and BAS (#INITMOV,0 ), USER INI), $BASE in the robot's
// base frame ($NULLFRAME), then PTP and LIN to the points the .dat declares. The first motion
// is an axis move to the solved joints of its target (an E6AXIS point: the BCO run, which thus
// reaches the configuration asmplan solved); every other point is an E6POS {X, Y, Z, A, B, C}
// (mm, degrees; KUKA's A, B, C turn about Z, Y and X, so they are the workcell's rz, ry, rx) with
// the Status and Turn of its solved joints (robot/kuka_status_turn.hpp), so the controller takes
// that solution. Joint speed is BAS(#VEL_PTP, %), path speed $VEL.CP in m/s. A rotating fixture
// is the external axes E1 (tilt) and E2 (roll) of every point, so robot and positioner move in
// one motion, as a KUKA two-axis positioner is taught. The tool held is written as its frame,
// $TOOL = {X, Y, Z, A, B, C} from the flange, and its mass as $LOAD.M, so the targets are poses
// of the point asmplan solved them for; a comment names the tool and its number (1-16: the
// cell's tool_changer.numbers, else numbered in order of first use).
//
// The .dat also declares, per point, its FDAT (that tool number, base 0) and, per speed, the
// PDAT or LDAT the pendant's inline forms would use. The module does not activate them
// (PDAT_ACT, FDAT_ACT with BAS(#PTP_PARAMS)): BAS would then set $TOOL from the controller's
// TOOL_DATA[n] instead of the frame the targets are solved for. The routines are local
// subprograms after the main program: $OUT[n] for the workcell's signals (1-4096) and WAIT SEC
// for actuation and dwell; each starts with WAIT SEC 0, which stops the advance run so that an
// output switches when the robot has arrived, not when the interpreter reads ahead. Needs the
// cell's arm: without solved joints there is no axis move and no Status and Turn. Checked by
// robot/krl_reader.hpp; not run on a controller or in KUKA.OfficeLite here.
#include "robot/krl_writer.hpp"
#include "robot/program_text.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>

#include "util/errors.hpp"
#include "robot/kuka_status_turn.hpp"
#include "taskplan/tool_frames.hpp"

namespace asmplan {

namespace {

class Module {
public:
    void line(const std::string& text) { text_ += text + "\r\n"; }
    const std::string& text() const { return text_; }

private:
    std::string text_;
};

}  // namespace

std::string krl_module_name(const std::string& product) {
    std::string name;
    for (char c : product) {
        const auto u = static_cast<unsigned char>(c);
        name += std::isalnum(u) && u < 0x80 ? c : '_';
    }
    if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) name.insert(name.begin(), 'P');
    if (name.size() > 24) {
        const std::uint32_t hash = name_hash(product);
        name = name.substr(0, 19) + fmt::format("_{:04X}", (hash ^ (hash >> 16)) & 0xffffu);
    }
    return name;
}

std::vector<ProgramFile> KrlWriter::write(const MotionProgram& program, const Workcell& cell, const std::string& date) const {
    check_job_date(date, "date");
    const std::string name = krl_module_name(program.name);
    for (const char* routine : routine::all)
        if (name == routine)
            throw ValidationError(fmt::format("product '{}': its module {} would have the name of its subprogram {}; rename the product",
                                              printable_ascii(program.name), name, routine));
    for (const OutputSignal& o : output_signals(cell))
        if (o.signal < 1 || o.signal > 4096)
            throw ValidationError(
                fmt::format("{}: {} is signal {}; a KR C4 has outputs $OUT[1]-$OUT[4096]", cell.source, o.field, o.signal));
    if (!cell.arm)
        throw ValidationError(fmt::format("{}: a KRL program needs the cell's KUKA arm (robot.arm): its first motion is an axis move to "
                                          "solved joints and every point carries the Status and Turn of its joints",
                                          cell.source));

    ToolNumbering tools(cell, 16, "KRL");
    bool has_station = false;
    for (const Motion& m : program.motions) has_station = has_station || m.kind == Motion::Kind::Station;
    const bool station = program.rotating_fixture && has_station;

    Module main, dat;
    main.line("&ACCESS RVP");
    main.line("&REL 1");
    main.line(fmt::format("DEF {}( )", name));
    for (const auto& l : wrap_comment(fmt::format("{} written by asmplan on {}", program.name, date), krl_comment_width))
        main.line("; " + l);
    for (const char* l : krl_ini_fold) main.line(l);
    main.line("$BASE = $NULLFRAME");
    main.line("$TOOL = $NULLFRAME");
    main.line("$LOAD.M = 0.000");
    dat.line("&ACCESS RVP");
    dat.line("&REL 1");
    dat.line("DEFDAT " + name);
    for (const auto& l : wrap_comment(fmt::format("the points of {}.src, written by asmplan on {}", name, date), krl_comment_width))
        dat.line("; " + l);

    double tilt = 0, roll = 0;
    std::optional<JointAngles> robot_at;
    Pose robot_pose = cell.safe_point;
    int tool_set = 0;
    double ptp_speed = -1, cp_speed = -1;
    std::set<std::string> called;
    std::map<double, int> ptp_data, cp_data;
    int points = 0;
    auto external = [&] { return fmt::format("E1 {:.4f},E2 {:.4f},E3 0.0,E4 0.0,E5 0.0,E6 0.0", station ? tilt : 0.0, station ? roll : 0.0); };
    // A point of the .dat: the first an axis position, the others Cartesian with Status and Turn.
    auto point = [&](const Pose& p, const JointAngles& q) {
        const std::string id = fmt::format("P{}", ++points);
        if (points == 1) {
            dat.line(fmt::format("DECL E6AXIS X{}={{A1 {:.4f},A2 {:.4f},A3 {:.4f},A4 {:.4f},A5 {:.4f},A6 {:.4f},{}}}", id, q[0], q[1], q[2], q[3],
                                 q[4], q[5], external()));
        } else {
            const KukaStatusTurn st = kuka_status_turn(*cell.arm, q);
            dat.line(fmt::format("DECL E6POS X{}={{X {:.3f},Y {:.3f},Z {:.3f},A {:.4f},B {:.4f},C {:.4f},S {},T {},{}}}", id, p.x, p.y, p.z, p.rz,
                                 p.ry, p.rx, st.status, st.turn, external()));
        }
        dat.line(fmt::format("DECL FDAT F{}={{TOOL_NO {},BASE_NO 0,IPO_FRAME #BASE}}", id, tool_set));
        return "X" + id;
    };
    auto hold = [&](const std::string& tool) {
        const int n = tools.number(tool);
        if (n == tool_set) return;
        tool_set = n;
        if (n == 0) {
            main.line("$TOOL = $NULLFRAME");
            main.line("$LOAD.M = 0.000");
            return;
        }
        const Pose tcp = tool_centre_point(cell, tool);
        const double* kg = cell.tool_payload(tool);
        for (const auto& l : wrap_comment(fmt::format("tool {}: {}", n, tool), krl_comment_width)) main.line("; " + l);
        main.line(fmt::format("$TOOL = {{X {:.3f}, Y {:.3f}, Z {:.3f}, A {:.4f}, B {:.4f}, C {:.4f}}}", tcp.x, tcp.y, tcp.z, tcp.rz,
                              tcp.ry, tcp.rx));
        main.line(fmt::format("$LOAD.M = {:.3f}", kg ? *kg : 0.0));
    };
    auto ptp = [&](const Pose& p, const JointAngles& q, double percent) {
        const double v = std::clamp(percent, 1.0, 100.0);
        if (v != ptp_speed) main.line(fmt::format("BAS(#VEL_PTP, {:.0f})", v));
        ptp_speed = v;
        if (!ptp_data.count(v)) ptp_data[v] = static_cast<int>(ptp_data.size()) + 1;
        main.line("PTP " + point(p, q));
    };
    auto solved = [&](const Motion& m) -> const JointAngles& {
        if (!m.joints) throw ValidationError(fmt::format("{}: a move of the program has no solved joints (robot.arm)", cell.source));
        return *m.joints;
    };
    for (const Motion& m : program.motions) {
        switch (m.kind) {
            case Motion::Kind::Comment:
                for (const auto& l : wrap_comment(m.text, krl_comment_width)) main.line("; " + l);
                break;
            case Motion::Kind::MoveJoint:
                hold(m.tool);
                ptp(m.target, solved(m), m.speed);
                robot_at = m.joints;
                robot_pose = m.target;
                break;
            case Motion::Kind::MoveLinear: {
                hold(m.tool);
                if (points == 0) {
                    // The BCO run is a PTP: the program starts with an axis move to this target.
                    ptp(m.target, solved(m), cell.vj_percent);
                    robot_at = m.joints;
                    robot_pose = m.target;
                    break;
                }
                const double v = std::clamp(m.speed / 1000, 0.001, 2.0);
                if (v != cp_speed) main.line(fmt::format("$VEL.CP = {:.3f}", v));
                cp_speed = v;
                if (!cp_data.count(v)) cp_data[v] = static_cast<int>(cp_data.size()) + 1;
                main.line("LIN " + point(m.target, solved(m)));
                robot_at = m.joints;
                robot_pose = m.target;
                break;
            }
            case Motion::Kind::Call:
                main.line(m.text + "( )");
                called.insert(m.text);
                break;
            case Motion::Kind::Timer: main.line(fmt::format("WAIT SEC {:.2f}", m.seconds)); break;
            case Motion::Kind::Station:
                tilt = m.tilt;
                roll = m.roll;
                if (station && robot_at) ptp(robot_pose, *robot_at, m.speed);
                break;
        }
    }
    main.line("END");
    const auto routines = routine_steps(cell);
    for (const std::string& routine : called) {
        main.line("");
        main.line(fmt::format("DEF {}( )", routine));
        main.line("WAIT SEC 0");
        for (const RoutineStep& step : routines.at(routine))
            main.line(step.signal ? fmt::format("$OUT[{}] = {}", step.signal, step.on ? "TRUE" : "FALSE")
                                  : fmt::format("WAIT SEC {:.2f}", step.seconds));
        main.line("END");
    }
    for (const auto& [v, n] : ptp_data) dat.line(fmt::format("DECL PDAT PPDAT{}={{VEL {:.3f},ACC 100.000,APO_DIST 100.000}}", n, v));
    for (const auto& [v, n] : cp_data)
        dat.line(fmt::format("DECL LDAT LCPDAT{}={{VEL {:.3f},ACC 100.000,APO_DIST 100.000,APO_FAC 50.000,ORI_TYP #VAR}}", n, v));
    dat.line("ENDDAT");
    return {{name + ".src", main.text()}, {name + ".dat", dat.text()}};
}

}  // namespace asmplan
