// SPDX-License-Identifier: Apache-2.0
// Detours around what a program's joint moves would hit (docs/robot-programs.md, "Planning
// around obstacles"): each joint move the collision check (collision/motion_check.hpp) found
// colliding is planned again in joint space (collision/joint_path_planner.hpp), and its path goes
// into the program as via points, joint moves to exact stops before the move's own target, so
// every dialect writes them and the cycle time counts them. Straight moves are not re-routed:
// their line is the task (an approach, an insertion), and one that collides is a failure.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "collision/joint_path_planner.hpp"
#include "collision/motion_check.hpp"

namespace asmplan {

struct Detour {
    int step = 0;
    int task_n = 0;
    std::string task;
    std::string tool;
    Contact avoided;             ///< the first contact of the straight joint move
    std::size_t via_points = 0;  ///< joint moves added before the target
    int iterations = 0;          ///< of the planner
};

struct DetourOutcome {
    std::vector<Detour> detours;
    std::vector<std::string> failures;  ///< a move that could not be re-routed, described for a user
    std::size_t poses_checked = 0;      ///< by the planner
};

// Re-routes every joint move `check` found colliding in `program` (solved for `cell`'s arm, as
// check_motions needs it), inserting the via points into `program`. Each move is planned with a
// seed drawn from options.seed and the move's place in the program, so a path does not depend on
// which other moves collide. The program is not re-checked here: check it again. With `shapes`,
// the parts are obstacles as check_motions puts them.
DetourOutcome plan_detours(MotionProgram& program, const Workcell& cell, const MotionCheck& check,
                           const JointPathOptions& options = {}, const AssemblyShapes* shapes = nullptr);

// "step 3, task 12 'move-above-fixture' with 'rivet gun 1': around scene box 'pillar' (obstacle), 3 via points".
std::string describe(const Detour& detour);

}  // namespace asmplan
