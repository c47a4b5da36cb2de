// SPDX-License-Identifier: Apache-2.0
#include "collision/motion_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "taskplan/tool_frames.hpp"
#include "util/errors.hpp"

namespace asmplan {

namespace {

// Beyond this many samples in one move the bounds cannot be met (a jump of the arm): the move is
// refused rather than checked coarsely.
constexpr std::size_t max_samples_per_move = 200000;

std::array<double, 6> as_array(const Pose& p) { return {p.x, p.y, p.z, p.rx, p.ry, p.rz}; }

struct Sample {
    double s = 0;
    JointAngles q{};
    std::array<double, 3> tcp{};
};

class MoveSampler {
public:
    MoveSampler(const RobotArm& arm, const MotionCheckOptions& options) : arm_(arm), options_(options) {}

    // The samples of one move, refined until every neighbouring pair meets the bounds.
    // `pose_at` gives the TCP pose of a straight move at s (null for a joint move).
    template <class PoseAt>
    std::vector<Sample> samples(const JointAngles& from, const JointAngles& to, const Pose& tcp, const PoseAt* pose_at) const {
        std::vector<Sample> out{make(0, from, tcp), make(1, to, tcp)};
        for (bool refined = true; refined;) {
            refined = false;
            std::vector<Sample> next{out.front()};
            for (std::size_t k = 1; k < out.size(); ++k) {
                const Sample& a = out[k - 1];
                const Sample& b = out[k];
                if (!close(a, b)) {
                    const double s = (a.s + b.s) / 2;
                    next.push_back(make(s, pose_at ? solve((*pose_at)(s), tcp, a.q) : lerp(a.q, b.q), tcp));
                    refined = true;
                }
                next.push_back(b);
            }
            out = std::move(next);
            if (out.size() > max_samples_per_move) throw ValidationError("the arm jumps on the way");
        }
        return out;
    }

private:
    Sample make(double s, const JointAngles& q, const Pose& tcp) const {
        const Frame3 flange = forward_kinematics(arm_, q);
        const Frame3 tool = frame_from_xyzrpy(as_array(tool_pose(pose_of(flange), tcp)));
        return {s, q, tool.p};
    }
    static Pose pose_of(const Frame3& f) {
        const auto x = xyzrpy_from_frame(f);
        return {x[0], x[1], x[2], x[3], x[4], x[5]};
    }
    static JointAngles lerp(const JointAngles& a, const JointAngles& b) {
        JointAngles q{};
        for (std::size_t k = 0; k < q.size(); ++k) q[k] = (a[k] + b[k]) / 2;
        return q;
    }
    JointAngles solve(const Pose& target, const Pose& tcp, const JointAngles& seed) const {
        const IkSolution s = inverse_kinematics(arm_, frame_from_xyzrpy(as_array(flange_pose(target, tcp))), seed);
        if (!s.joints) throw ValidationError("the straight line leaves the arm's reach: " + s.failure);
        return *s.joints;
    }
    bool close(const Sample& a, const Sample& b) const {
        if (options_.max_tcp_step_mm > 0 &&
            std::hypot(a.tcp[0] - b.tcp[0], a.tcp[1] - b.tcp[1], a.tcp[2] - b.tcp[2]) > options_.max_tcp_step_mm)
            return false;
        if (options_.max_joint_step_deg > 0)
            for (std::size_t k = 0; k < a.q.size(); ++k)
                if (std::abs(a.q[k] - b.q[k]) > options_.max_joint_step_deg) return false;
        return true;
    }

    const RobotArm& arm_;
    MotionCheckOptions options_;
};

}  // namespace

MotionCheck check_motions(const MotionProgram& program, const Workcell& cell, const MotionCheckOptions& options) {
    const CellWorld world(cell);
    const MoveSampler sampler(*cell.arm, options);
    MotionCheck out;
    out.options = options;
    const IkSolution home = inverse_kinematics(*cell.arm, frame_from_xyzrpy(as_array(cell.safe_point)), JointAngles{});
    if (!home.joints)
        throw ValidationError(
            fmt::format("{}: safe_point: out of reach of the {}: {}", cell.source, cell.arm->name, home.failure));
    JointAngles at = *home.joints;
    Pose at_pose = cell.safe_point;
    for (std::size_t index = 0; index < program.motions.size(); ++index) {
        const Motion& m = program.motions[index];
        if (m.kind != Motion::Kind::MoveJoint && m.kind != Motion::Kind::MoveLinear) continue;
        if (!m.joints)
            throw ValidationError(
                fmt::format("motion {} of step {} has no joint target: solve the program for its arm first", index, m.step));
        const Pose tcp = tool_centre_point(cell, m.tool);
        const bool straight = m.kind == Motion::Kind::MoveLinear;
        if (straight && m.from) at_pose = *m.from;
        const Pose start = at_pose;
        const auto pose_at = [&](double s) {
            Pose p = m.target;
            p.x = start.x + s * (m.target.x - start.x);
            p.y = start.y + s * (m.target.y - start.y);
            p.z = start.z + s * (m.target.z - start.z);
            return p;
        };
        std::vector<Sample> samples;
        try {
            samples = straight ? sampler.samples(at, *m.joints, tcp, &pose_at)
                               : sampler.samples(at, *m.joints, tcp, static_cast<const decltype(pose_at)*>(nullptr));
        } catch (const ValidationError& e) {
            throw ValidationError(fmt::format("{}: step {}, task {} '{}': {}", cell.source, m.step, m.task_n, m.task, e.what()));
        }
        // The straight strokes of a tool change put the tool into its changer slot or take it out.
        std::vector<std::string> allowed;
        if (straight && m.category == TaskCategory::ToolChange) allowed.emplace_back("changer");
        std::set<std::pair<std::string, std::string>> seen;
        for (const Sample& sample : samples) {
            for (Contact& c : world.contacts(sample.q, m.tool, allowed)) {
                if (!seen.insert({c.body, c.obstacle}).second) continue;
                out.collisions.push_back({index, m.step, m.task_n, m.task, m.tool, std::move(c), sample.s, sample.q});
            }
        }
        out.samples += samples.size();
        ++out.moves;
        at = *m.joints;
        at_pose = m.target;
    }
    return out;
}

std::string describe(const MotionCollision& c) {
    return fmt::format("step {}, task {} '{}'{}: {} hits {}, {:.0f}% along the move", c.step, c.task_n, c.task,
                       c.tool.empty() ? std::string() : fmt::format(" with '{}'", c.tool), c.contact.body, c.contact.obstacle,
                       100 * c.fraction);
}

}  // namespace asmplan
