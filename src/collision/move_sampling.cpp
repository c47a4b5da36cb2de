// SPDX-License-Identifier: Apache-2.0
#include "collision/move_sampling.hpp"

#include <cmath>

#include "taskplan/tool_frames.hpp"
#include "util/errors.hpp"

namespace asmplan {

namespace {

// Beyond this many samples in one move the bounds cannot be met (a jump of the arm): the move is
// refused rather than checked coarsely.
constexpr std::size_t max_samples_per_move = 200000;

JointAngles midpoint(const JointAngles& a, const JointAngles& b) {
    JointAngles q{};
    for (std::size_t k = 0; k < q.size(); ++k) q[k] = (a[k] + b[k]) / 2;
    return q;
}

}  // namespace

std::vector<MoveSample> MoveSampler::joint_move(const JointAngles& from, const JointAngles& to, const Pose& tcp) const {
    return refine(from, to, tcp, nullptr);
}

std::vector<MoveSample> MoveSampler::straight_move(const JointAngles& from, const JointAngles& to, const Pose& tcp,
                                                   const std::function<Pose(double)>& pose_at) const {
    return refine(from, to, tcp, &pose_at);
}

std::vector<MoveSample> MoveSampler::refine(const JointAngles& from, const JointAngles& to, const Pose& tcp,
                                            const std::function<Pose(double)>* pose_at) const {
    std::vector<MoveSample> out{make(0, from, tcp), make(1, to, tcp)};
    for (bool refined = true; refined;) {
        refined = false;
        std::vector<MoveSample> next{out.front()};
        for (std::size_t k = 1; k < out.size(); ++k) {
            const MoveSample& a = out[k - 1];
            const MoveSample& b = out[k];
            if (!close(a, b)) {
                const double s = (a.s + b.s) / 2;
                JointAngles q = midpoint(a.joints, b.joints);
                if (pose_at) {
                    const IkSolution solved = inverse_kinematics(arm_, frame_of(flange_pose((*pose_at)(s), tcp)), a.joints);
                    if (!solved.joints) throw ValidationError("the straight line leaves the arm's reach: " + solved.failure);
                    q = *solved.joints;
                }
                next.push_back(make(s, q, tcp));
                refined = true;
            }
            next.push_back(b);
        }
        out = std::move(next);
        if (out.size() > max_samples_per_move) throw ValidationError("the arm jumps on the way");
    }
    return out;
}

MoveSample MoveSampler::make(double s, const JointAngles& joints, const Pose& tcp) const {
    const Pose tool = tool_pose(pose_of(forward_kinematics(arm_, joints)), tcp);
    return {s, joints, {tool.x, tool.y, tool.z}};
}

bool MoveSampler::close(const MoveSample& a, const MoveSample& b) const {
    if (options_.max_tcp_step_mm > 0 &&
        std::hypot(a.tcp[0] - b.tcp[0], a.tcp[1] - b.tcp[1], a.tcp[2] - b.tcp[2]) > options_.max_tcp_step_mm)
        return false;
    if (options_.max_joint_step_deg > 0)
        for (std::size_t k = 0; k < a.joints.size(); ++k)
            if (std::abs(a.joints[k] - b.joints[k]) > options_.max_joint_step_deg) return false;
    return true;
}

}  // namespace asmplan
