// SPDX-License-Identifier: Apache-2.0
// What a written program means on its controller: for every bundled cell with an arm and every
// dialect that arm speaks, the controller's own reading of the file (forward kinematics of the
// joint targets it is given, times the tool frame the file makes active) is the pose asmplan
// planned, to 0.01 mm; the configuration flags written are those of the solved joints; a longer
// tool moves the flange, not the tip; the UR5e's cycle time is the one its written speeds and
// accelerations give. The file is parsed here, from its text, independently of the writers.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>

#include "io/product_json.hpp"
#include "io/robot_json.hpp"
#include "io/workcell_json.hpp"
#include "kinematics/kinematics.hpp"
#include "util/errors.hpp"
#include "objective/metrics.hpp"
#include "robot/jbi_arm_check.hpp"
#include "robot/jbi_reader.hpp"
#include "robot/kuka_status_turn.hpp"
#include "robot/program_writer.hpp"
#include "robot/yaskawa_type.hpp"
#include "solvers/operators.hpp"
#include "taskplan/cycle_time.hpp"
#include "taskplan/motion.hpp"
#include "taskplan/task_plan.hpp"
#include "../support/frame_math.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

constexpr double deg = M_PI / 180;

using testing::times;

// R = Rz(rz) Ry(ry) Rx(rx): the fixed angles of INFORM's Rx, Ry, Rz and of KUKA's C, B, A.
Frame3 from_fixed_angles(double x, double y, double z, double rx, double ry, double rz) {
    const double a = rx * deg, b = ry * deg, c = rz * deg;
    const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c), sc = std::sin(c);
    Frame3 f;
    f.p = {x, y, z};
    f.r = {cc * cb, cc * sb * sa - sc * ca, cc * sb * ca + sc * sa, sc * cb, sc * sb * sa + cc * ca, sc * sb * ca - cc * sa, -sb, cb * sa, cb * ca};
    return f;
}

// URScript's p[x, y, z, rx, ry, rz]: metres and a rotation vector (Rodrigues).
Frame3 from_rotation_vector(const std::array<double, 6>& p) {
    Frame3 f;
    f.p = {p[0] * 1000, p[1] * 1000, p[2] * 1000};
    const double angle = std::sqrt(p[3] * p[3] + p[4] * p[4] + p[5] * p[5]);
    if (angle < 1e-12) return f;
    const double kx = p[3] / angle, ky = p[4] / angle, kz = p[5] / angle;
    const double c = std::cos(angle), s = std::sin(angle), v = 1 - c;
    f.r = {kx * kx * v + c,      kx * ky * v - kz * s, kx * kz * v + ky * s, kx * ky * v + kz * s, ky * ky * v + c,
           ky * kz * v - kx * s, kx * kz * v - ky * s, ky * kz * v + kx * s, kz * kz * v + c};
    return f;
}

std::vector<double> numbers_in(const std::string& text) {
    std::vector<double> out;
    static const std::regex number("-?[0-9]+(\\.[0-9]+)?");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it) out.push_back(std::stod(it->str()));
    return out;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        out.push_back(line);
    }
    return out;
}

struct Cell {
    std::string product, workcell;
};

// Every bundled cell with an arm and the product it is laid out for (AS1's cell needs the CAD
// import from ../shared and is covered by the CAD tests).
const std::vector<Cell> arm_cells{{"punching_machine", "punching_machine"}, {"motor_drive", "motor_drive"},
                                  {"wall_rack", "wall_rack"},               {"eccentric_milling", "eccentric_milling"},
                                  {"fourteen_component", "fourteen_component"}, {"rocker_arm", "rocker_arm"},
                                  {"punching_machine", "punching_machine_ur5e"}, {"punching_machine", "punching_machine_kr6"}};

struct Planned {
    Workcell cell;
    MotionProgram motions;
};

Planned planned(const Cell& c, unsigned seed = 3) {
    const Product product = read_product_file(testing::product_path(c.product));
    const Problem pb = compile_problem(product);
    Planned out;
    out.cell = read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/" + c.workcell + ".json");
    Rng rng(seed);
    const std::vector<int> sequence = ops::random_feasible(pb, rng);
    out.motions = build_motions(plan_tasks(pb, sequence, evaluate(pb, sequence, true), out.cell), out.cell);
    return out;
}

// The solved joints of each robot position a program writes, in order: every move, and with a
// rotating fixture every positioner turn (the robot holds its position).
std::vector<JointAngles> written_joints(const MotionProgram& program, bool station_moves) {
    std::vector<JointAngles> out;
    for (const Motion& m : program.motions) {
        if (m.kind == Motion::Kind::MoveJoint || m.kind == Motion::Kind::MoveLinear) out.push_back(*m.joints);
        else if (m.kind == Motion::Kind::Station && station_moves && !out.empty()) out.push_back(out.back());
    }
    return out;
}

void expect_same_pose(const Frame3& controller, const Frame3& planned, const std::string& where) {
    const auto [mm, degrees] = frame_distance(controller, planned);
    EXPECT_LE(mm, 0.01) << where;
    EXPECT_LE(degrees, 0.01) << where;
}

// INFORM: each C position under the ///TOOL it is taught with is the pose of that tool's
// centre point; the controller's tool file n holds the cell's TCP of tool n.
void check_inform(const Planned& p, const std::vector<ProgramFile>& files, bool against_arm = false) {
    const JbiJob job = read_jbi(files.front().content, files.front().name);
    ASSERT_TRUE(job.relative);
    EXPECT_EQ(job.frame, "ROBOT");
    bool station = false;
    for (const Motion& m : p.motions.motions) station = station || m.kind == Motion::Kind::Station;
    const std::vector<JointAngles> joints = written_joints(p.motions, station && p.cell.rotating_fixture);
    // The tool held at each position, from the motions.
    std::vector<std::string> tools;
    for (const Motion& m : p.motions.motions) {
        if (m.kind == Motion::Kind::MoveJoint || m.kind == Motion::Kind::MoveLinear) tools.push_back(m.tool);
        else if (m.kind == Motion::Kind::Station && station && p.cell.rotating_fixture && !tools.empty()) tools.push_back(tools.back());
    }
    std::size_t k = 0;
    static const std::regex position("C([0-9]{5})=(.*)");
    for (const std::string& line : lines_of(files.front().content)) {
        std::smatch m;
        if (!std::regex_match(line, m, position)) continue;
        ASSERT_LT(k, joints.size());
        const std::vector<double> v = numbers_in(m[2]);
        ASSERT_EQ(v.size(), 6u) << line;
        const Pose* tcp = tools[k].empty() ? nullptr : p.cell.tool_centre(tools[k]);
        const Frame3 tool = tcp ? from_fixed_angles(tcp->x, tcp->y, tcp->z, tcp->rx, tcp->ry, tcp->rz) : Frame3{};
        expect_same_pose(times(forward_kinematics(*p.cell.arm, joints[k]), tool), from_fixed_angles(v[0], v[1], v[2], v[3], v[4], v[5]),
                         p.cell.source + " " + line);
        // The ///RCONF it stands under is the type of the solved joints.
        EXPECT_EQ(job.robot_types[k], yaskawa_type(*p.cell.arm, joints[k]).flags())
            << line;
        ++k;
    }
    EXPECT_EQ(k, joints.size());
    // program --check with the cell: every position reachable by the arm in the ///RCONF written
    // (49 inverse-kinematics solves per position: for the cells asked, to keep the sanitizer run short).
    if (against_arm) EXPECT_EQ(check_jbi_against_arm(job, p.cell, files.front().name), static_cast<int>(joints.size()));
}

// URScript: movej's joints through forward kinematics and the TCP of the last set_tcp are the
// planned tool pose; movel's pose is that of the solved joints.
void check_urscript(const Planned& p, const std::vector<ProgramFile>& files) {
    std::vector<const Motion*> moves;
    for (const Motion& m : p.motions.motions)
        if (m.kind == Motion::Kind::MoveJoint || m.kind == Motion::Kind::MoveLinear) moves.push_back(&m);
    Frame3 tcp;
    std::size_t k = 0;
    for (const std::string& line : lines_of(files.front().content)) {
        if (line.rfind("  set_tcp(", 0) == 0) {
            const std::vector<double> v = numbers_in(line);
            ASSERT_EQ(v.size(), 6u);
            tcp = from_rotation_vector({v[0], v[1], v[2], v[3], v[4], v[5]});
            continue;
        }
        const bool movej = line.rfind("  movej(", 0) == 0, movel = line.rfind("  movel(", 0) == 0;
        if (!movej && !movel) continue;
        ASSERT_LT(k, moves.size());
        const Motion& m = *moves[k++];
        const std::vector<double> v = numbers_in(line.substr(0, line.find("a=")));
        ASSERT_EQ(v.size(), 6u) << line;
        const Frame3 planned_pose =
            from_fixed_angles(m.target.x, m.target.y, m.target.z, m.target.rx, m.target.ry, m.target.rz);
        if (movej) {
            ASSERT_NE(line.find("movej(["), std::string::npos) << "a joint target, not a pose: " << line;
            JointAngles q{};
            for (std::size_t a = 0; a < 6; ++a) q[a] = v[a] / deg;
            expect_same_pose(times(forward_kinematics(*p.cell.arm, q), tcp), planned_pose, line);
        } else {
            expect_same_pose(from_rotation_vector({v[0], v[1], v[2], v[3], v[4], v[5]}), times(forward_kinematics(*p.cell.arm, *m.joints), tcp),
                             line);
            expect_same_pose(from_rotation_vector({v[0], v[1], v[2], v[3], v[4], v[5]}), planned_pose, line);
        }
    }
    EXPECT_EQ(k, moves.size());
}

// KRL: each point of the .dat a PTP or LIN goes to, with the $TOOL frame in force, is the pose of
// the solved joints: the first an axis point (the joints themselves), the others Cartesian with
// the Status and Turn of those joints.
void check_krl(const Planned& p, const std::vector<ProgramFile>& files) {
    ASSERT_EQ(files.size(), 2u);
    bool station = false;
    for (const Motion& m : p.motions.motions) station = station || m.kind == Motion::Kind::Station;
    const std::vector<JointAngles> joints = written_joints(p.motions, station && p.cell.rotating_fixture);
    // The .dat's points, read from its text.
    std::map<std::string, std::vector<double>> points;
    std::map<std::string, bool> axis;
    static const std::regex declaration("DECL (E6AXIS|E6POS) (XP[0-9]+)=\\{(.*)\\}");
    for (const std::string& line : lines_of(files[1].content)) {
        std::smatch m;
        if (!std::regex_match(line, m, declaration)) continue;
        points[m[2]] = numbers_in(std::regex_replace(m[3].str(), std::regex("[AE][1-6] "), " "));
        axis[m[2]] = m[1] == "E6AXIS";
    }
    Frame3 tool;
    std::size_t k = 0;
    static const std::regex motion("(PTP|LIN) (XP[0-9]+)");
    for (const std::string& line : lines_of(files[0].content)) {
        if (line.rfind("$TOOL = ", 0) == 0) {
            const std::vector<double> v = numbers_in(line);
            tool = v.empty() ? Frame3{} : from_fixed_angles(v[0], v[1], v[2], v[5], v[4], v[3]);
            continue;
        }
        std::smatch m;
        if (!std::regex_match(line, m, motion)) continue;
        ASSERT_LT(k, joints.size());
        ASSERT_TRUE(points.count(m[2])) << line;
        const std::vector<double>& v = points[m[2]];
        const Frame3 reached = times(forward_kinematics(*p.cell.arm, joints[k]), tool);
        if (axis[m[2]]) {
            // The controller goes to these joint angles: they are the solved ones.
            EXPECT_EQ(k, 0u) << "only the BCO run is an axis move";
            JointAngles q{};
            for (std::size_t a = 0; a < 6; ++a) q[a] = v[a];
            expect_same_pose(times(forward_kinematics(*p.cell.arm, q), tool), reached, line);
        } else {
            ASSERT_GE(v.size(), 8u) << line;
            expect_same_pose(reached, from_fixed_angles(v[0], v[1], v[2], v[5], v[4], v[3]), line);
            const KukaStatusTurn st = kuka_status_turn(*p.cell.arm, joints[k]);
            EXPECT_EQ(static_cast<int>(v[6]), st.status) << line;
            EXPECT_EQ(static_cast<int>(v[7]), st.turn) << line;
            // The Turn written is the sign of each solved axis, read here bit by bit.
            for (std::size_t a = 0; a < 6; ++a) EXPECT_EQ((static_cast<int>(v[7]) >> a) & 1, joints[k][a] < 0 ? 1 : 0) << line;
        }
        ++k;
    }
    EXPECT_EQ(k, joints.size());
}

TEST(ControllerTruth, EveryWrittenTargetIsTheToolPoseTheControllerReaches) {
    int dialects = 0;
    for (const Cell& c : arm_cells) {
        const Planned p = planned(c);
        ASSERT_TRUE(p.cell.arm) << c.workcell;
        for (const std::string& dialect : p.cell.arm->dialects) {
            ++dialects;
            const std::vector<ProgramFile> files = make_program_writer(dialect)->write(p.motions, p.cell, "2026/12/17 08:00");
            SCOPED_TRACE(c.workcell + " " + dialect);
            if (dialect == "inform") check_inform(p, files, c.workcell == "punching_machine");
            else if (dialect == "urscript") check_urscript(p, files);
            else if (dialect == "krl") check_krl(p, files);
            else ADD_FAILURE() << "no check for " << dialect;
        }
    }
    EXPECT_EQ(dialects, 8);
}

// A rack turned about z puts the wrist past 90 and 180 degrees of R: the type written follows.
// The flipped wrist (R + 180, -B, T + 180) reaches the same flange pose and is another type, so
// the ///RCONF written pins the solution asmplan solved, not the other one.
TEST(ControllerTruth, TheRconfWrittenPinsTheSolvedWrist) {
    Planned p = planned({"punching_machine", "punching_machine"});
    Workcell& cell = p.cell;
    int k = 0;
    for (auto& [id, slot] : cell.rack) slot.rz = (k++ % 4) * 75.0;
    const Product product = read_product_file(testing::product_path("punching_machine"));
    const Problem pb = compile_problem(product);
    Rng rng(3);
    const std::vector<int> sequence = ops::random_feasible(pb, rng);
    p.motions = build_motions(plan_tasks(pb, sequence, evaluate(pb, sequence, true), cell), cell);
    const std::vector<ProgramFile> files = make_program_writer("inform")->write(p.motions, cell, "2026/12/17 08:00");
    check_inform(p, files, true);
    std::set<std::array<int, 6>> types;
    for (const auto& t : read_jbi(files.front().content, files.front().name).robot_types) types.insert(t);
    EXPECT_GE(types.size(), 2u) << "turned rack slots and the fixture ask for more than one wrist type";
    int flipped = 0;
    for (const Motion& m : p.motions.motions) {
        if (!m.joints) continue;
        JointAngles other = *m.joints;
        other[3] += other[3] > 0 ? -180 : 180;
        other[4] = -other[4];
        other[5] += other[5] > 0 ? -180 : 180;
        const auto [mm, degrees] = frame_distance(forward_kinematics(*cell.arm, other), forward_kinematics(*cell.arm, *m.joints));
        ASSERT_LE(mm, 1e-6);
        ASSERT_LE(degrees, 1e-6);
        EXPECT_NE(yaskawa_type(*cell.arm, other), yaskawa_type(*cell.arm, *m.joints));
        ++flipped;
    }
    EXPECT_GT(flipped, 50);
}

// The tips go where the task plan says whatever the tool's length; the flange stands back by
// the difference along the tool's axis.
TEST(ControllerTruth, ALongerToolMovesTheFlangeNotTheTip) {
    Planned long_tool = planned({"punching_machine", "punching_machine"});
    Planned short_tool = planned({"punching_machine", "punching_machine"});
    long_tool.cell.tool_tcp["*"] = Pose{0, 0, 150, 0, 0, 0};
    short_tool.cell.tool_tcp["*"] = Pose{0, 0, 50, 0, 0, 0};
    const Product product = read_product_file(testing::product_path("punching_machine"));
    const Problem pb = compile_problem(product);
    Rng rng(3);
    const std::vector<int> sequence = ops::random_feasible(pb, rng);
    for (Planned* p : {&long_tool, &short_tool})
        p->motions = build_motions(plan_tasks(pb, sequence, evaluate(pb, sequence, true), p->cell), p->cell);
    ASSERT_EQ(long_tool.motions.motions.size(), short_tool.motions.motions.size());
    int compared = 0;
    for (std::size_t k = 0; k < long_tool.motions.motions.size(); ++k) {
        const Motion& a = long_tool.motions.motions[k];
        const Motion& b = short_tool.motions.motions[k];
        if (!a.joints) continue;
        const Frame3 fa = forward_kinematics(*long_tool.cell.arm, *a.joints), fb = forward_kinematics(*short_tool.cell.arm, *b.joints);
        const double apart = std::hypot(fa.p[0] - fb.p[0], fa.p[1] - fb.p[1], fa.p[2] - fb.p[2]);
        if (a.tool.empty()) {
            // No tool held (going for the first one): the target is the flange in both.
            EXPECT_LE(apart, 0.01);
            continue;
        }
        // Changer slots are flange poses: the flange goes there with either tool.
        const bool at_changer = a.task == "mount-tool" || a.task == "tool-change";
        if (at_changer) {
            EXPECT_LE(apart, 0.01) << k;
            continue;
        }
        EXPECT_LE(frame_distance(from_fixed_angles(a.target.x, a.target.y, a.target.z, a.target.rx, a.target.ry, a.target.rz),
                                 from_fixed_angles(b.target.x, b.target.y, b.target.z, b.target.rx, b.target.ry, b.target.rz))
                      .first,
                  1e-9)
            << "the tip's target does not depend on the tool";
        EXPECT_NEAR(apart, 100.0, 0.01) << k;
        // Back along the tool's axis: the flange's z.
        const double along = (fa.p[0] - fb.p[0]) * fa.r[2] + (fa.p[1] - fb.p[1]) * fa.r[5] + (fa.p[2] - fb.p[2]) * fa.r[8];
        EXPECT_NEAR(along, -100.0, 0.01) << k;
        ++compared;
    }
    EXPECT_GT(compared, 50);
}

double by_hand(double d, double v, double a) {
    d = std::abs(d);
    if (d == 0) return 0;
    return d >= v * v / a ? d / v + v / a : 2 * std::sqrt(d / a);
}

// Three joint moves and a straight one of the UR5e cell's script, timed by hand from the a= and
// v= written in it (a leading-axis trapezoid of the largest joint turn; the TCP's for movel),
// equal asmplan's cycle-time figures for the same motions.
TEST(ControllerTruth, TheUr5eCycleTimeIsTheOneItsWrittenSpeedsGive) {
    const Planned p = planned({"punching_machine", "punching_machine_ur5e"});
    const std::string script = make_program_writer("urscript")->write(p.motions, p.cell, "2026/12/17 08:00").front().content;
    const CycleTime cycle = estimate_cycle_time(p.motions, p.cell);
    std::vector<std::size_t> move_index;
    for (std::size_t k = 0; k < p.motions.motions.size(); ++k)
        if (p.motions.motions[k].kind == Motion::Kind::MoveJoint || p.motions.motions[k].kind == Motion::Kind::MoveLinear)
            move_index.push_back(k);
    std::vector<std::string> moves;
    std::vector<bool> new_tcp;  // a set_tcp since the previous move: the point moved is another one
    bool tcp_set = false;
    for (const std::string& line : lines_of(script)) {
        if (line.rfind("  set_tcp(", 0) == 0) tcp_set = true;
        if (line.rfind("  movej(", 0) != 0 && line.rfind("  movel(", 0) != 0) continue;
        moves.push_back(line);
        new_tcp.push_back(tcp_set);
        tcp_set = false;
    }
    ASSERT_EQ(moves.size(), move_index.size());
    int joint_checked = 0, linear_checked = 0;
    for (std::size_t k = 1; k < moves.size() && (joint_checked < 3 || linear_checked < 1); ++k) {
        const std::vector<double> now = numbers_in(moves[k]), before = numbers_in(moves[k - 1]);
        ASSERT_EQ(now.size(), 8u) << moves[k];
        const double a = now[6], v = now[7];
        if (moves[k].rfind("  movej([", 0) == 0 && moves[k - 1].rfind("  movej([", 0) == 0 && joint_checked < 3) {
            double largest = 0;
            for (std::size_t j = 0; j < 6; ++j) largest = std::max(largest, std::abs(now[j] - before[j]));
            EXPECT_NEAR(cycle.per_motion[move_index[k]], by_hand(largest, v, a), 1e-4) << moves[k];
            EXPECT_GT(largest, 0.01);
            ++joint_checked;
        } else if (moves[k].rfind("  movel(", 0) == 0 && moves[k - 1].rfind("  movel(", 0) == 0 && !new_tcp[k] && linear_checked < 1) {
            const double d = std::hypot(now[0] - before[0], now[1] - before[1], now[2] - before[2]);
            const Motion& m = p.motions.motions[move_index[k]];
            // Straight moves whose joints must slow down are longer than the TCP profile.
            if (m.path_joint_s > by_hand(d, v, a)) continue;
            EXPECT_NEAR(cycle.per_motion[move_index[k]], by_hand(d, v, a), 1e-4) << moves[k];
            ++linear_checked;
        }
    }
    EXPECT_EQ(joint_checked, 3);
    EXPECT_EQ(linear_checked, 1);
}

TEST(ControllerTruth, ADialectTheArmDoesNotSpeakIsRefused) {
    const Planned p = planned({"punching_machine", "punching_machine"});
    EXPECT_EQ(program_dialect_for(p.cell, ""), "inform");
    for (const std::string other : {"urscript", "krl"}) {
        try {
            program_dialect_for(p.cell, other);
            ADD_FAILURE() << other << " accepted for the GP7";
        } catch (const ValidationError& e) {
            const std::string text = e.what();
            EXPECT_NE(text.find("Yaskawa Motoman GP7"), std::string::npos) << text;
            EXPECT_NE(text.find("which reads inform"), std::string::npos) << text;
        }
    }
    const Planned ur = planned({"punching_machine", "punching_machine_ur5e"});
    EXPECT_EQ(program_dialect_for(ur.cell, ""), "urscript");
    EXPECT_THROW(program_dialect_for(ur.cell, "inform"), ValidationError);
    const Planned kuka = planned({"punching_machine", "punching_machine_kr6"});
    EXPECT_EQ(program_dialect_for(kuka.cell, ""), "krl");
    // A cell without an arm (the simple timing model) takes any dialect.
    Workcell armless = p.cell;
    armless.arm.reset();
    EXPECT_EQ(program_dialect_for(armless, "urscript"), "urscript");
    EXPECT_EQ(program_dialect_for(armless, ""), "inform");
}

}  // namespace
}  // namespace asmplan
