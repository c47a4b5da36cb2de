// SPDX-License-Identifier: Apache-2.0
// The poses a collision check visits along one move of the arm (docs/robot-programs.md,
// "Collision checking"). A joint move is the straight line in joint space between its two joint
// positions, as the controllers interpolate it (MOVJ, PTP, movej); a straight move is the
// straight line of the tool's centre point, each sample solved from the last as the program's
// targets are (taskplan/joint_targets.hpp). Samples are refined by halving until two neighbours
// are within the step bounds: their tool centre points at most max_tcp_step_mm apart and no
// joint turning more than max_joint_step_deg between them. The program's check
// (collision/motion_check.hpp) and the motion planner (collision/joint_path_planner.hpp) both
// sample here, so a planned path is checked as finely as the program it goes into.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "kinematics/kinematics.hpp"
#include "model/robot_arm.hpp"
#include "taskplan/approach_distance.hpp"
#include "taskplan/motion.hpp"

namespace asmplan {

struct MotionCheckOptions {
    double max_tcp_step_mm = 5.0;     ///< 0: not bounded
    double max_joint_step_deg = 2.0;  ///< 0: not bounded
    /// How far every sample must stay from whatever it could hit: half the tool-centre-point
    /// step, so that between two samples, where the arm's points travel about that far, nothing
    /// touches unseen.
    double clearance_mm = collision_clearance_mm;
};

struct MoveSample {
    double s = 0;  ///< where along the move, 0 its start and 1 its end
    JointAngles joints{};
    std::array<double, 3> tcp{};  ///< the tool centre point, mm in the base frame
};

class MoveSampler {
public:
    MoveSampler(const RobotArm& arm, const MotionCheckOptions& options) : arm_(arm), options_(options) {}

    /// The samples of the joint-space line from `from` to `to` with the tool whose centre point
    /// is `tcp` on the flange, both ends included.
    std::vector<MoveSample> joint_move(const JointAngles& from, const JointAngles& to, const Pose& tcp) const;
    /// The samples of a straight move: `pose_at(s)` is the tool centre point's pose at s in [0, 1].
    /// Throws ValidationError when the line leaves the arm's reach or the arm jumps on the way.
    std::vector<MoveSample> straight_move(const JointAngles& from, const JointAngles& to, const Pose& tcp,
                                          const std::function<Pose(double)>& pose_at) const;

private:
    std::vector<MoveSample> refine(const JointAngles& from, const JointAngles& to, const Pose& tcp,
                                   const std::function<Pose(double)>* pose_at) const;
    MoveSample make(double s, const JointAngles& joints, const Pose& tcp) const;
    bool close(const MoveSample& a, const MoveSample& b) const;

    const RobotArm& arm_;
    MotionCheckOptions options_;
};

}  // namespace asmplan
