// SPDX-License-Identifier: Apache-2.0
// How far before its place a part's straight insertion starts (docs/robot-programs.md, "The
// parts in the check"). The cell's approach_mm is enough for a part that sits on the assembly;
// a part that goes in through others (a rod through two brackets' holes, a screw through a plate)
// would still be inside them that far out, where the joint move that brings it there passes
// closer than the collision check's clearance. The insertion then starts where the part is
// clear of every part already in the fixture whose bounding box it shares a cross-section with,
// along its direction: its box wholly before theirs, by twice the check's clearance (on the
// clearance's edge itself the meshes' tessellation decides).
#pragma once

#include <utility>
#include <vector>

#include "cad/assembly_shapes.hpp"
#include "model/direction.hpp"

namespace asmplan {

// How far every pose the collision check samples must stay from whatever it could hit
// (collision/move_sampling.hpp's MotionCheckOptions): half its 5 mm step of the tool's point.
inline constexpr double collision_clearance_mm = 2.5;

// The distance (mm, at least `at_least`) before item `item` of `part`'s place, along `direction`,
// at which it is `clearance` clear of `placed` (part, item) in the assembly frame. A part
// without a shape or a mounting in `shapes` gets `at_least`.
double clear_approach_mm(const AssemblyShapes& shapes, int part, int item, Direction direction,
                         const std::vector<std::pair<int, int>>& placed, double clearance, double at_least);

}  // namespace asmplan
