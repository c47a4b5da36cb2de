// SPDX-License-Identifier: Apache-2.0
// The task-level plan: the typed tasks the CLIPS rules of rules/task-planning.clp derive from an
// evaluated sequence (Mishra and Deb 2017 section 2.3).
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "objective/metrics.hpp"
#include "model/workcell.hpp"

namespace asmplan {

struct Task {
    int n = 0;              // order, from 1
    int step = 0;           // step of the sequence (0: before the first)
    std::string type;       // mount-tool, tool-change, reorient-fixture, init, move-safe, ...
    int part = 0;           // part id, 0 when none
    std::string target;     // rack:ID, fixture, safe, changer:TOOL
    std::string tool;       // the tool a mount or change puts on
    std::string from;       // the tool taken off, or the previous direction
    std::string direction;  // assembly direction, for motions along it
    std::string via;        // a radial part's move along X before its direction (Song et al. 2014 ±YRa)
    int repeat = 1;         // how many times the task is done in place
    int item = 0;           // which item of the part (1..count) a pick, insert or fasten handles; 0: none
};

struct TaskPlan {
    std::string product;
    std::vector<int> sequence;  // 1-based ids
    std::vector<Task> tasks;
    // Where each item of a part is mounted, from the product (Part::mounting); a part not
    // listed sits at the assembly origin.
    std::map<int, std::vector<std::array<double, 3>>> mounting;
    int count(const std::string& type) const;
};

// `metrics` must come from evaluate(..., with_steps = true) of `sequence`.
TaskPlan plan_tasks(const Problem& problem, const std::vector<int>& sequence, const Metrics& metrics,
                    const Workcell& cell, const std::string& rules_path = "");

nlohmann::json task_plan_to_json(const TaskPlan& plan);
std::string task_plan_table(const TaskPlan& plan);

}  // namespace asmplan
