// SPDX-License-Identifier: Apache-2.0
// A collision-free path in joint space between two joint positions of the arm, for a joint move
// of the program that hits something (docs/robot-programs.md, "Planning around obstacles").
//
// Bidirectional RRT (RRT-Connect: Kuffner and LaValle, "RRT-Connect: An Efficient Approach to
// Single-Query Path Planning", ICRA 2000) as OMPL implements it (Debian libompl-dev; Sucan, Moll
// and Kavraki, "The Open Motion Planning Library", IEEE Robotics & Automation Magazine 2012),
// then OMPL's path simplifier: random shortcuts between the path's vertices (reduceVertices).
//
// Departures, each for a reason a user sees:
// - The budget is a number of planner iterations, not seconds, and every random draw comes from
//   the seed (a seeded state sampler, a seeded simplifier, a linear nearest-neighbour search
//   instead of GNAT, whose pivots are drawn from OMPL's global generator): the same seed gives the
//   same path on any machine and under any load.
// - An edge is valid when every sample the program's own check would take on it
//   (collision/move_sampling.hpp: ≤ 5 mm of tool-centre-point travel and ≤ 2° of each joint) is
//   clear, so the planner accepts exactly what the check accepts.
// - Shortcuts join vertices only, not points inside edges (OMPL's shortcutPath), and every edge of
//   the result is checked again from its own ends, as the program's check will sample it; no
//   B-spline smoothing: each via point is an exact stop of the controller (no blending), so the
//   arm follows the joint-space lines that were checked, and smoothing would only add stops.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "collision/cell_world.hpp"
#include "collision/move_sampling.hpp"

namespace asmplan {

struct JointPathOptions {
    std::uint64_t seed = 1;
    int max_iterations = 4000;    ///< RRT-Connect's iterations before it gives up
    int simplify_attempts = 200;  ///< shortcuts tried on the path found
    MotionCheckOptions steps;     ///< the sampling of every edge
};

struct JointPath {
    bool found = false;
    std::vector<JointAngles> via;   ///< the joint positions passed between start and goal, in order
    int iterations = 0;             ///< of the planner
    std::size_t poses_checked = 0;  ///< collision queries, the simplifier's included
    std::string failure;            ///< why none was found
    Contact blocking;               ///< when the start or the goal itself collides: what with
};

// The path from `from` to `to` of the arm holding `tool` (whose centre point on the flange is
// `tcp`), every pose within the arm's joint limits and clear of the cell, and of the parts as
// `parts` puts them (the part carried, the parts in the fixture; none: no part is checked).
// `from` and `to` are expected clear; when one is not, no search is made and `blocking` says
// what it hits.
JointPath plan_joint_path(const CellWorld& world, const RobotArm& arm, const JointAngles& from, const JointAngles& to,
                          const Pose& tcp, const std::string& tool, const JointPathOptions& options = {},
                          const MotionParts* parts = nullptr);

}  // namespace asmplan
