// The URScript writer: the same motion program as a Universal Robots script.
//
// Poses become p[x, y, z, rx, ry, rz] in metres and a rotation vector (converted from the
// fixed-angle rx, ry, rz of the workcell); movej takes the joint speed as a share of pi rad/s,
// movel the TCP speed in m/s. In a cell with a real arm (robot.arm) movej goes to the joint
// angles solved for its target, as RoboDK's UR post sends joint targets, so the controller
// never picks another inverse-kinematics branch. The routines are local functions setting the
// same digital outputs as the INFORM sub-jobs: the workcell numbers its signals from 1 (INFORM's
// OT#(1) ...), the controller's standard digital outputs are 0-7, so signal n is output n - 1
// and a signal above 8 is refused. Each tool pick sets the tool's TCP and payload (set_tcp,
// set_payload, from the workcell's tool_changer.tcp and payload_kg), and a release resets
// them. The positioner is driven through two output float registers.
#include "robot/urscript_writer.hpp"
#include "robot/program_text.hpp"

#include <fmt/format.h>

#include <cmath>

#include "model/errors.hpp"
#include <numbers>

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

std::vector<ProgramFile> UrScriptWriter::write(const MotionProgram& program, const Workcell& cell, const std::string& date) const {
    const std::string name = "asmplan_" + function_name(job_name_for(program.name));
    check_job_date(date, "the program date (--date)");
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
    auto set_tool = [&](const std::string& tool) {
        if (tool == held) return;
        held = tool;
        if (tool.empty()) {
            s += "  set_tcp(p[0, 0, 0, 0, 0, 0])\n  set_payload(0.0)\n";
            return;
        }
        const auto tcp = cell.tool_tcp.find(tool);
        const Pose offset = tcp == cell.tool_tcp.end() ? Pose{0, 0, 0, 0, 0, 0} : tcp->second;
        const auto kg = cell.tool_payload_kg.find(tool);
        if (tcp == cell.tool_tcp.end() || kg == cell.tool_payload_kg.end())
            s += "  # the workcell gives no TCP or payload for " + printable_ascii(tool) + ": the flange and 0 kg\n";
        s += fmt::format("  set_tcp({})\n  set_payload({:.3f})\n", pose(offset), kg == cell.tool_payload_kg.end() ? 0.0 : kg->second);
    };
    for (const Motion& m : program.motions) {
        if (m.kind == Motion::Kind::MoveJoint || m.kind == Motion::Kind::MoveLinear) set_tool(m.tool);
        switch (m.kind) {
            case Motion::Kind::Comment: s += "  # " + printable_ascii(m.text) + "\n"; break;
            case Motion::Kind::MoveJoint:
                if (m.joints) {
                    const JointAngles& q = *m.joints;
                    const double r = std::numbers::pi / 180;
                    s += fmt::format("  movej([{:.6f}, {:.6f}, {:.6f}, {:.6f}, {:.6f}, {:.6f}], a=1.4, v={:.4f})\n", q[0] * r, q[1] * r,
                                     q[2] * r, q[3] * r, q[4] * r, q[5] * r, std::numbers::pi * m.speed / 100);
                } else {
                    s += fmt::format("  movej({}, a=1.4, v={:.4f})\n", pose(m.target), std::numbers::pi * m.speed / 100);
                }
                break;
            case Motion::Kind::MoveLinear:
                s += fmt::format("  movel({}, a={:.3f}, v={:.4f})\n", pose(m.target), cell.robot.tcp_accel_mm_s2 / 1000, m.speed / 1000);
                break;
            case Motion::Kind::Call: s += "  " + function_name(m.text) + "()\n"; break;
            case Motion::Kind::Timer: s += fmt::format("  sleep({:.2f})\n", m.seconds); break;
            case Motion::Kind::Station: {
                const double angle = std::max(std::fabs(m.tilt - tilt), std::fabs(m.roll - roll));
                s += fmt::format("  turn_fixture({:.1f}, {:.1f}, {:.2f})\n", m.tilt, m.roll,
                                 angle / (cell.positioner_speed_deg_s * m.speed / 100));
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
