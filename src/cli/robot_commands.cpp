// taskplan, program, plan: from a sequence to a robot program and its cycle time.
#include "cli/commands.hpp"

#include "constraints/shell.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <cstdlib>
#include <sstream>
#include <unistd.h>

#include "cli/progress.hpp"
#include "constraints/feasibility.hpp"
#include "experiments/compare.hpp"
#include "kbs/resource_selection.hpp"
#include "robot/jbi_reader.hpp"
#include "robot/program_writer.hpp"
#include "taskplan/cycle_time.hpp"
#include "taskplan/motion.hpp"
#include "taskplan/task_plan.hpp"
#include "taskplan/workcell.hpp"
#include "io/product_json.hpp"
#include "io/product_store.hpp"
#include "io/resource_json.hpp"
#include "io/file.hpp"
#include "io/result_json.hpp"
#include "model/errors.hpp"
#include "model/validation.hpp"
#include "report/html_report.hpp"
#include "report/precedence_graph.hpp"
#include "report/table.hpp"
#include "solvers/registry.hpp"

namespace asmplan::cli {

using nlohmann::json;

int cmd_taskplan(const ProgramArgs& a, std::ostream& out) {
    const auto loaded = load(a.source);
    const Problem& pb = loaded->problem;
    const std::vector<int> seq = sequence_from_ids(pb, sequence_argument(a.sequence, a.plan_file));
    const Workcell cell = workcell_for(loaded->product, a.workcell, a.source);
    const Metrics m = evaluate(pb, seq, true);
    if (!m.feasible) throw ValidationError(fmt::format("{}: the sequence is not feasible ({} violations)", loaded->product.source, m.violations));
    const TaskPlan plan = plan_tasks(pb, seq, m, cell, a.rules);
    if (!a.out_dir.empty()) write_text_file_atomic(a.out_dir, task_plan_to_json(plan).dump(2) + "\n");
    if (a.json) out << task_plan_to_json(plan).dump(2) << "\n";
    else
        out << fmt::format("product '{}', sequence {}: {} tasks, {} tool changes, {} reorientations\n\n", plan.product,
                           join_ids(seq), plan.tasks.size(), plan.count("tool-change"),
                           plan.count("reorient-fixture") + plan.count("reorient-wrist"))
            << task_plan_table(plan);
    return exit_ok;
}

int cmd_program(const ProgramArgs& a, std::ostream& out) {
    if (!a.check.empty()) {
        const JbiJob job = read_jbi_file(a.check);
        out << fmt::format("{}: ok: job {}, {} robot and {} station positions, {} instructions, calls {}\n", a.check, job.name,
                           job.robot_positions, job.station_positions, job.instructions.size(), fmt::join(job.calls, ","));
        return exit_ok;
    }
    const auto loaded = load(a.source);
    const Problem& pb = loaded->problem;
    const std::vector<int> seq = sequence_from_ids(pb, sequence_argument(a.sequence, a.plan_file));
    const Workcell cell = workcell_for(loaded->product, a.workcell, a.source);
    const Pipeline p = run_pipeline(pb, seq, cell, a.dialect, a.date, a.rules);
    if (a.out_dir.empty()) throw UsageError("--out DIR is required to write the program");
    write_files(a.out_dir, p.files, out);
    if (a.json) out << cycle_time_to_json(p.cycle).dump(2) << "\n";
    else out << cycle_time_report(p.cycle);
    return exit_ok;
}

int cmd_plan(const PlanArgs& a, std::ostream& out) {
    if (a.save && a.source.db.empty()) throw UsageError("--save needs --db FILE --product NAME");
    auto loaded = load(a.source);
    std::string tools_note = "tools as given in the product";
    if (a.select_tools) {
        loaded->product = select_tools_for(loaded->product, catalogue_for(a.source, a.catalogue), "", a.mu, a.allow_unassigned);
        loaded->problem = compile_problem(loaded->product);
        tools_note = "tools selected by rules/resource-selection.clp";
    }
    const Problem& pb = loaded->problem;
    const Objective objective = make_objective(objective_spec_for(a.objective, pb), pb);
    SolverOptions options;
    options.seed = a.seed;
    const SolveResult r = run_solver(a.algo, pb, objective, StopCondition{}, options);
    if (r.best.empty() || !r.metrics.feasible) {
        out << "no feasible sequence found\n";
        return exit_no_plan;
    }
    const Workcell cell = workcell_for(loaded->product, a.workcell, a.source);
    const Pipeline p = run_pipeline(pb, r.best, cell, a.dialect, a.date, "");
    if (!a.out_dir.empty()) {
        std::ostringstream silent;
        write_files(a.out_dir, p.files, a.json ? silent : out);
        write_text_file_atomic((std::filesystem::path(a.out_dir) / "taskplan.json").string(), task_plan_to_json(p.tasks).dump(2) + "\n");
    }
    if (a.save) {
        ProductStore store(a.source.db, true);
        SavedPlan plan = saved_plan(a.source, pb, objective, a.algo, r,
                                    {{"select_tools", a.select_tools}, {"dialect", a.dialect}, {"cycle_time_s", p.cycle.total}});
        plan.program = p.files.front().content;
        store.save_plan(plan);
    }
    if (a.json) {
        json j = result_to_json(pb, objective, a.algo, r, false);
        j["tasks"] = task_plan_to_json(p.tasks)["tasks"];
        j["cycle_time"] = cycle_time_to_json(p.cycle);
        json files = json::array();
        for (const auto& f : p.files) files.push_back(f.name);
        j["program_files"] = files;
        j["dialect"] = a.dialect;
        out << j.dump(2) << "\n";
        return exit_ok;
    }
    out << fmt::format("product '{}' ({} parts), {}\n", loaded->product.name, pb.n, tools_note);
    out << fmt::format("sequence ({}, {}, {}): {}\n", a.algo, objective.spec, to_string(r.status), join_ids(r.best));
    out << fmt::format("  direction changes {}, tool changes {}, stability index {}\n", r.metrics.direction_changes,
                       r.metrics.tool_changes, r.metrics.stability_index);
    if (pb.is_shell()) {
        const Metrics m = evaluate(pb, r.best, true);
        std::vector<std::string> steps;
        for (std::size_t k = 0; k < m.steps.size(); ++k)
            steps.push_back(fmt::format("{} {}", m.steps[k].part,
                                        shell_direction_notation(pb, m.steps[k].part - 1,
                                                                 direction_bit(m.steps[k].direction), k == 0)));
        out << fmt::format("  directions (seeds/002): {}\n  redirections D {}, subassembly separations G {}\n",
                           fmt::join(steps, ", "), m.direction_changes, m.separations);
    }
    out << fmt::format("task plan: {} tasks, {} tool changes, {} fixture reorientations\n", p.tasks.tasks.size(),
                       p.tasks.count("tool-change"), p.tasks.count("reorient-fixture") + p.tasks.count("reorient-wrist"));
    out << fmt::format("robot program ({}): {} file(s), main job {}\n", a.dialect, p.files.size(), p.files.front().name);
    out << cycle_time_report(p.cycle);
    return exit_ok;
}

}  // namespace asmplan::cli
