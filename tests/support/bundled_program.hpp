// SPDX-License-Identifier: Apache-2.0
// A bundled product planned on its bundled cell and written in a dialect: what the program
// writer tests share.
#pragma once

#include <string>
#include <vector>

#include "io/product_json.hpp"
#include "io/robot_json.hpp"
#include "io/workcell_json.hpp"
#include "objective/metrics.hpp"
#include "objective/objective.hpp"
#include "robot/program_writer.hpp"
#include "solvers/registry.hpp"
#include "taskplan/motion.hpp"
#include "taskplan/task_plan.hpp"
#include "paths.hpp"

namespace asmplan::testing {

struct Program {
    Product product;
    Problem pb;
    Workcell cell;
    MotionProgram motions;
    std::vector<ProgramFile> files;
    Program(const std::string& name, const std::vector<int>* sequence = nullptr, bool rotating = true,
            const std::string& dialect = "inform")
        : product(read_product_file(product_path(name))) {
        pb = compile_problem(product);
        cell = read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/" + name + ".json");
        cell.rotating_fixture = rotating;
        // The bundled cells' GP7 speaks INFORM only. URScript's structure is tested without the
        // arm (the simple timing model, where a cell takes every dialect); KRL needs solved
        // joints, so its tests put the KUKA KR 6 R900 in the same layout.
        if (dialect == "urscript") cell.arm.reset();
        if (dialect == "krl") {
            cell.arm = bundled_robot("kuka_kr6_r900_sixx");
            cell.arm_ref = "kuka_kr6_r900_sixx";
        }
        std::vector<int> seq;
        if (sequence) seq = *sequence;
        else seq = run_solver("exact", pb, make_objective(name == "fourteen_component" ? "mishra-deb"
                                                    : name == "rocker_arm"       ? "song"
                                                                                 : "lakshman",
                                                    pb),
                              StopCondition{}, SolverOptions{}).best;
        const TaskPlan plan = plan_tasks(pb, seq, evaluate(pb, seq, true), cell);
        motions = build_motions(plan, cell);
        files = make_program_writer(dialect)->write(motions, cell, "2026/12/12 08:00");
    }
};

}  // namespace asmplan::testing
