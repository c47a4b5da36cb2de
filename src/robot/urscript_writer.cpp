// SPDX-License-Identifier: Apache-2.0
// The URScript writer: the same motion program as a Universal Robots e-Series script.
//
// Poses become p[x, y, z, rx, ry, rz] in metres and a rotation vector (converted from the
// fixed-angle rx, ry, rz of the workcell); they are poses of the active TCP, which set_tcp makes
// the held tool's centre point (taskplan/tool_frames.hpp), so movel means what asmplan solved.
// movej goes to the joint angles solved for its target when the cell names an arm (as RoboDK's UR
// post sends joint targets, so the controller never picks another inverse-kinematics branch)
// with a= and v= from the same limits the cycle-time model times it with (joint_move_limits:
// one source for both); movel with the TCP acceleration and speed the model uses. The routines
// are local functions setting the same digital outputs as the INFORM sub-jobs: the workcell
// numbers its signals from 1 (INFORM's OT#(1) ...), the controller's standard digital outputs are
// 0-7, so signal n is output n - 1 and a signal above 8 is refused. Each tool pick sets the tool's
// TCP and payload: set_target_payload from PolyScope 5.10 (robot.controller_version; set_payload
// before), and a release resets them. The positioner is driven through two output float
// registers and waited for as long as the model says it turns. Checked by robot/urscript_reader.hpp.
#include "robot/urscript_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "util/errors.hpp"
#include "robot/program_text.hpp"
#include "taskplan/cycle_time.hpp"
#include "taskplan/tool_frames.hpp"

namespace asmplan {

namespace {

// Fixed XYZ angles (degrees) to a rotation vector (radians).
std::array<double, 3> rotation_vector(double rx, double ry, double rz) {
    const double d = std::numbers::pi / 180;
    const double a = rx * d, b = ry * d, c = rz * d;
    // R = Rz(c) Ry(b) Rx(a)
    const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c), sc = std::sin(c);
    const double r00 = cc * cb, r01 = cc * sb * sa - sc * ca, r02 = cc * sb * ca + sc * sa;
    const double r10 = sc * cb, r11 = sc * sb * sa + cc * ca, r12 = sc * sb * ca - cc * sa;
    const double r20 = -sb, r21 = cb * sa, r22 = cb * ca;
    const double cos_angle = std::clamp((r00 + r11 + r22 - 1) / 2, -1.0, 1.0);
    const double angle = std::acos(cos_angle);
    if (angle < 1e-9) return {0, 0, 0};
    if (std::numbers::pi - angle < 1e-6) {
        // Near 180 degrees: the axis from the diagonal.
        const double x = std::sqrt(std::max(0.0, (r00 + 1) / 2)), y = std::sqrt(std::max(0.0, (r11 + 1) / 2)),
                     z = std::sqrt(std::max(0.0, (r22 + 1) / 2));
        const double sy = r01 + r10 >= 0 ? 1 : -1, sz = r02 + r20 >= 0 ? 1 : -1;
        return {angle * x, angle * y * (x > 0 ? sy : 1), angle * z * (x > 0 ? sz : 1)};
    }
    const double k = angle / (2 * std::sin(angle));
    return {k * (r21 - r12), k * (r02 - r20), k * (r10 - r01)};
}

std::string pose(const Pose& p) {
    const auto r = rotation_vector(p.rx, p.ry, p.rz);
    return fmt::format("p[{:.6f}, {:.6f}, {:.6f}, {:.6f}, {:.6f}, {:.6f}]", p.x / 1000, p.y / 1000, p.z / 1000, r[0], r[1], r[2]);
}

std::string function_name(const std::string& routine) {
    std::string s;
    for (char c : routine) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

std::string payload_function(const Workcell& cell) {
    if (cell.controller_version.empty()) return "set_target_payload";
    int major = 0, minor = 0;
    std::sscanf(cell.controller_version.c_str(), "%d.%d", &major, &minor);
    return major > 5 || (major == 5 && minor >= 10) ? "set_target_payload" : "set_payload";
}

std::vector<ProgramFile> UrScriptWriter::write(const MotionProgram& program, const Workcell& cell, const std::string& date) const {
    const std::string name = "asmplan_" + function_name(job_name_for(program.name));
    check_job_date(date, "date");
    // Standard digital outputs 0-7 for the cell's signals 1-8.
    for (const OutputSignal& o : output_signals(cell))
        if (o.signal < 1 || o.signal > 8)
            throw ValidationError(fmt::format("{}: {} is signal {}; a Universal Robots controller has standard digital outputs 0-7, "
                                              "which are the workcell's signals 1-8",
                                              cell.source, o.field, o.signal));
    std::string s = fmt::format("# {} written by asmplan on {}\ndef {}():\n", printable_ascii(program.name), date, name);
    for (const auto& [routine, steps] : routine_steps(cell)) {
        s += "  def " + function_name(routine) + "():\n";
        for (const RoutineStep& step : steps)
            s += step.signal ? fmt::format("    set_standard_digital_out({}, {})\n", step.signal - 1, step.on ? "True" : "False")
                             : fmt::format("    sleep({:.2f})\n", step.seconds);
        s += "  end\n";
    }
    s += "  def turn_fixture(tilt, roll, seconds):\n    write_output_float_register(0, tilt)\n"
         "    write_output_float_register(1, roll)\n    sleep(seconds)\n  end\n";
    double tilt = 0, roll = 0;
    std::string held;
    const bool target_payload = payload_function(cell) == "set_target_payload";
    auto set_tool = [&](const std::string& tool) {
        if (tool == held) return;
        held = tool;
        const Pose tcp = tool_centre_point(cell, tool);
        const double* kg = tool.empty() ? nullptr : cell.tool_payload(tool);
        if (!tool.empty() && (!cell.tool_centre(tool) || !kg))
            s += "  # the workcell gives no " + std::string(cell.tool_centre(tool) ? "payload" : "TCP or payload") + " for " +
                 printable_ascii(tool) + ": " + (cell.tool_centre(tool) ? "0 kg" : "the flange and 0 kg") + "\n";
        // The payload's centre of gravity is not in the workcell: the flange.
        s += fmt::format("  set_tcp({})\n  {}({:.3f}, [0.0, 0.0, 0.0])\n", pose(tcp), target_payload ? "set_target_payload" : "set_payload",
                         kg ? *kg : 0.0);
    };
    for (const Motion& m : program.motions) {
        if (m.kind == Motion::Kind::MoveJoint || m.kind == Motion::Kind::MoveLinear) set_tool(m.tool);
        switch (m.kind) {
            case Motion::Kind::Comment: s += "  # " + printable_ascii(m.text) + "\n"; break;
            case Motion::Kind::MoveJoint:
            {
                const double r = std::numbers::pi / 180;
                const JointMoveLimits limits = joint_move_limits(cell, m.speed);
                const std::string av = fmt::format("a={:.6f}, v={:.6f}", limits.accel_deg_s2 * r, limits.speed_deg_s * r);
                if (m.joints) {
                    const JointAngles& q = *m.joints;
                    s += fmt::format("  movej([{:.6f}, {:.6f}, {:.6f}, {:.6f}, {:.6f}, {:.6f}], {})\n", q[0] * r, q[1] * r, q[2] * r,
                                     q[3] * r, q[4] * r, q[5] * r, av);
                } else {
                    s += fmt::format("  movej({}, {})\n", pose(m.target), av);
                }
                break;
            }
            case Motion::Kind::MoveLinear:
                s += fmt::format("  movel({}, a={:.6f}, v={:.6f})\n", pose(m.target), cell.robot.tcp_accel_mm_s2 / 1000,
                                 std::min(m.speed, cell.robot.tcp_speed_mm_s) / 1000);
                break;
            case Motion::Kind::Call: s += "  " + function_name(m.text) + "()\n"; break;
            case Motion::Kind::Timer: s += fmt::format("  sleep({:.2f})\n", m.seconds); break;
            case Motion::Kind::Station: {
                const double angle = std::max(std::fabs(m.tilt - tilt), std::fabs(m.roll - roll));
                s += fmt::format("  turn_fixture({:.1f}, {:.1f}, {:.3f})\n", m.tilt, m.roll, positioner_turn_s(cell, angle, m.speed));
                tilt = m.tilt;
                roll = m.roll;
                break;
            }
        }
    }
    s += "end\n" + name + "()\n";
    return {{name + ".script", s}};
}

}  // namespace asmplan
