// SPDX-License-Identifier: Apache-2.0
// The report's charts, each one SVG element with an id, labelled axes, ticks and a legend for
// every colour: the sequence timeline, the Gantt chart of the robot's cycle, the cycle time per
// step, and the convergence curves of a comparison.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "constraints/problem.hpp"
#include "objective/metrics.hpp"
#include "taskplan/cycle_time.hpp"
#include "taskplan/motion.hpp"
#include "taskplan/task_plan.hpp"

namespace asmplan {

// One column per step: the part (id and name), its tool and its direction, tool and direction
// changes marked, and a legend of the tool and direction colours.
std::string timeline_svg(const Problem& problem, const Metrics& metrics);

// The cycle on the robot's time axis: a row per step, a bar per task from its start to its
// end (the task's motions timed as in the cycle time), coloured by what the time is spent on;
// tool changes and reorientations marked across all rows.
std::string gantt_svg(const Problem& problem, const TaskPlan& tasks, const MotionProgram& motions, const CycleTime& cycle);

// The seconds of each step, labelled with the step's part.
std::string cycle_steps_svg(const Problem& problem, const TaskPlan& tasks, const CycleTime& cycle);

// Per algorithm of a comparison (the JSON of `compare --json --history`): the mean over runs
// of the best-so-far value, and the best run, against evaluations on a log axis.
std::string convergence_svg(const nlohmann::json& comparison);

// A Pareto front as the report shows it: criteria names, each point's values as a user reads
// them (the stability index positive), which of them is larger-is-better, and the plan's values.
struct FrontView {
    std::vector<std::string> criteria;
    std::vector<bool> larger_is_better;
    std::vector<std::vector<double>> points;
    std::vector<std::vector<int>> sequences;  // part ids
    std::optional<std::vector<double>> plan;  // the values of the sequence the report shows
    std::string how;                          // "proven (exact)" or the heuristic that found it
};

// The front on its first two criteria (the others in the table beside it), each point a dot, the
// plan's point ringed and labelled; a point that hides another on these two axes says so in its
// tooltip.
std::string front_svg(const FrontView& front);

// A tool's colour: by its index among the problem's tools (Problem::tool_names), so a tool has
// the same colour in every plan of a product and on every page that shows one; a step without
// tool data is grey. The palette has 12 colours: a product with more tools repeats them.
std::string tool_colour(int tool);

// The colour of each task-time category, in legend order.
const std::vector<std::pair<std::string, std::string>>& category_colours();

}  // namespace asmplan
