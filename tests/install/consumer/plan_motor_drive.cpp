// SPDX-License-Identifier: Apache-2.0
// Plans the bundled motor drive through the installed library: the whole pipeline, with the
// rules and data found under the installed share/asmplan.
#include <iostream>

#include "planning/planner.hpp"
#include "planning/sources.hpp"
#include "util/data_paths.hpp"

int main() {
    using namespace asmplan;
    set_share_dir(ASMPLAN_SHARE_DIR);
    try {
        const Product product = read_product({default_data_dir() + "/products/motor_drive.json", "", ""});
        PlanRequest request;
        request.solve.objective = "lakshman";
        request.program.workcell = require_workcell(product, "");
        request.program.date = "2026/01/01 00:00";
        const PlanResult plan = asmplan::plan(product, request);
        const Metrics& m = plan.solve.result.metrics;
        std::cout << "data " << default_data_dir() << "\n"
                  << "status " << to_string(plan.solve.result.status) << "\n"
                  << "changes " << m.direction_changes + m.tool_changes << "\n"
                  << "files " << plan.execution.files.size() << "\n"
                  << "cycle " << plan.execution.cycle.total << "\n";
    } catch (const std::exception& e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
    return 0;
}
