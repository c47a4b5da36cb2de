// SPDX-License-Identifier: Apache-2.0
// The motion program's targets as joint angles of the cell's arm: each target is a pose of the
// held tool's centre point, solved for the flange through the tool (taskplan/tool_frames.hpp),
// each from the previous one (one configuration along the program), straight moves checked
// along their path.
#pragma once

#include "model/workcell.hpp"
#include "taskplan/motion.hpp"
#include "taskplan/task_plan.hpp"

namespace asmplan {

// The arm's joints at the cell's safe point, where every program starts: the solution nearest the
// zero position. Throws ValidationError when the safe point is out of reach. The cell must have
// an arm.
JointAngles safe_point_joints(const Workcell& cell);

// Sets Motion::joints of every move. Throws ValidationError naming the step, the part, the task
// and the target when a target is out of reach, needs a joint beyond its limits, or when a
// straight move passes a singularity or cannot be followed without a jump of the arm's
// configuration. Does nothing in a cell without an arm.
void solve_joint_targets(MotionProgram& program, const TaskPlan& plan, const Workcell& cell);

}  // namespace asmplan
