#include "cli/cli.hpp"
#include "cli/commands.hpp"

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

namespace asmplan {

using namespace cli;

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, bool terminal) {
    CLI::App app{"asmplan: robotic assembly planning — tools, sequences, robot programs"};
    app.name("asmplan");
    app.require_subcommand(1);
    app.footer("Exit codes: 0 ok, 1 no feasible plan, 2 bad input or usage.");

    bool json_out = false;
    bool quiet = false;
    const CLI::Validator seed_check(
        [](std::string& text) {
            return !text.empty() && text[0] == '-' ? std::string("a seed is a non-negative integer; got " + text) : std::string();
        },
        "SEED");
    app.add_flag("--quiet,-q", quiet, "no progress output");

    auto* check = app.add_subcommand("check", "Validate a product file and report what it holds");
    ProductSource source;
    add_product_options(check, source);
    check->add_flag("--json", json_out, "machine-readable output");
    check->footer("Example: asmplan check data/products/motor_drive.json");

    std::string sequence;
    std::vector<std::string> objectives;
    auto* eval = app.add_subcommand("eval", "Evaluate one sequence: counts, choices, every objective");
    add_product_options(eval, source);
    eval->add_option("--sequence,-s", sequence, "comma-separated part ids, e.g. 1,2,3")->required();
    eval->add_option("--objective,-o", objectives, "objective spec (repeatable; default: all presets)");
    eval->add_flag("--json", json_out, "machine-readable output");
    eval->footer("Example: asmplan eval data/products/motor_drive.json --sequence 1,5,3,2,11,7,8,4,9,12,6,10");

    SolveArgs solve_args;
    auto* solve = app.add_subcommand("solve", "Find the best sequence with an algorithm");
    add_product_options(solve, solve_args.source);
    solve->add_flag("--save", solve_args.save, "save the plan in the database given by --db");
    solve->add_flag("--select-tools", solve_args.select_tools, "choose grippers and tools with the CLIPS rules first");
    solve->add_option("--catalogue", solve_args.catalogue, "resource catalogue for --select-tools");
    solve->add_option("--rules", solve_args.rules, "rule file for --select-tools (default rules/resource-selection.clp)");
    solve->add_flag("--allow-unassigned", solve_args.allow_unassigned, "plan even if a part has no fitting resource");
    solve->add_option("--mu", solve_args.mu, "friction coefficient for --select-tools")->capture_default_str()->check(CLI::PositiveNumber);
    solve->add_option("--algo,-a", solve_args.algo, "algorithm id (see `asmplan algorithms`)")->capture_default_str();
    solve->add_option("--objective,-o", solve_args.objective,
                      "objective spec NAME[:key=value,...]; auto: song for a shell product, else lakshman")
        ->capture_default_str();
    solve->add_option("--param,-p", solve_args.params, "algorithm parameter key=value (repeatable)");
    solve->add_option("--preset", solve_args.preset, "named parameter preset, e.g. paper");
    solve->add_option("--seed", solve_args.seed, "random seed")->capture_default_str()->check(seed_check);
    solve->add_option("--threads", solve_args.threads, "worker threads")->check(CLI::Range(1, 256));
    solve->add_option("--list", solve_args.list, "exact: list up to N optimal sequences")->check(CLI::Range(0, 1000000));
    solve->add_option("--time-limit", solve_args.seconds, "stop after this many seconds (0: none)")
        ->check(CLI::NonNegativeNumber);
    solve->add_option("--max-evaluations", solve_args.evaluations, "stop after this many evaluations (0: none)");
    solve->add_option("--max-iterations", solve_args.iterations, "stop after this many iterations (0: none)");
    solve->add_flag("--history", solve_args.history, "include the convergence history in --json output");
    solve->add_flag("--json", solve_args.json, "machine-readable output");
    solve->footer("Example: asmplan solve data/products/punching_machine.json --algo exact --objective lakshman --list 5");

    CompareArgs compare_args;
    auto* compare = app.add_subcommand("compare", "Run several algorithms many times: the table of seeds/000 Table 2");
    add_product_options(compare, compare_args.source);
    compare->add_option("--algos", compare_args.algos, "comma-separated algorithm ids")->capture_default_str();
    compare->add_option("--objective,-o", compare_args.objective,
                        "objective spec NAME[:key=value,...]; auto: song for a shell product, else lakshman")
        ->capture_default_str();
    compare->add_option("--runs", compare_args.runs, "independent runs per algorithm")->capture_default_str()->check(CLI::Range(1, 1000000));
    compare->add_option("--seed", compare_args.seed, "seed of run 0; run r uses seed + r")->capture_default_str()->check(seed_check);
    compare->add_option("--threads", compare_args.threads, "worker threads (results do not depend on it)")
        ->check(CLI::Range(1, 256));
    compare->add_option("--param,-p", compare_args.params, "key=value for every algorithm that has it, or algo.key=value");
    compare->add_option("--preset", compare_args.preset, "preset for every algorithm that has it, e.g. paper");
    compare->add_option("--sweep", compare_args.sweep, "key=v1,v2,...: a parameter sweep (seeds/000 Table 1)");
    compare->add_option("--time-limit", compare_args.seconds, "per run, seconds (0: none)")->check(CLI::NonNegativeNumber);
    compare->add_option("--max-evaluations", compare_args.evaluations, "per run (0: none)");
    compare->add_flag("--history", compare_args.history, "include convergence histories in --json output");
    compare->add_flag("--json", compare_args.json, "machine-readable output with every run");
    compare->footer("Example: asmplan compare data/products/punching_machine.json --algos cs,ihs,ga --runs 30 --threads 2");

    SelectArgs select_args;
    auto* select = app.add_subcommand("select-tools", "Choose a gripper or tool for every part with the CLIPS rules");
    add_product_options(select, select_args.source);
    select->add_option("--catalogue", select_args.catalogue,
                       "resource catalogue JSON (default: the database's resources, else data/resources/catalogue.json)");
    select->add_option("--rules", select_args.rules, "rule file (default rules/resource-selection.clp)");
    select->add_option("--mu", select_args.mu, "friction coefficient in m*g/(2*mu)")->capture_default_str()->check(CLI::PositiveNumber);
    select->add_option("--write", select_args.write, "write the product with the selected tools to this JSON file");
    select->add_flag("--write-db", select_args.write_db, "store the selected tools in the database given by --db");
    select->add_flag("--allow-unassigned", select_args.allow_unassigned, "exit 0 even if a part has no fitting resource");
    select->add_flag("--json", select_args.json, "machine-readable output");
    select->footer("Example: asmplan select-tools data/products/punching_machine.json --catalogue data/resources/catalogue.json");

    ProgramArgs taskplan_args;
    auto* taskplan = app.add_subcommand("taskplan", "The task-level plan of a sequence (rules/task-planning.clp)");
    add_product_options(taskplan, taskplan_args.source);
    taskplan->add_option("--sequence,-s", taskplan_args.sequence, "comma-separated part ids");
    taskplan->add_option("--plan", taskplan_args.plan_file, "a JSON file with a sequence (e.g. from solve --json)");
    taskplan->add_option("--workcell", taskplan_args.workcell, "workcell JSON (default data/workcells/PRODUCT.json)");
    taskplan->add_option("--rules", taskplan_args.rules, "task-planning rule file");
    taskplan->add_option("--out", taskplan_args.out_dir, "write the task plan JSON to this file");
    taskplan->add_flag("--json", taskplan_args.json, "machine-readable output");
    taskplan->footer("Example: asmplan taskplan data/products/fourteen_component.json --sequence 1,2,3,4,5,6,7,8,9,10,11,12,13,14");

    ProgramArgs program_args;
    auto* program = app.add_subcommand("program", "Write the robot program of a sequence, or check a .JBI job");
    add_product_options(program, program_args.source);
    program->add_option("--sequence,-s", program_args.sequence, "comma-separated part ids");
    program->add_option("--plan", program_args.plan_file, "a JSON file with a sequence (e.g. from solve --json)");
    program->add_option("--workcell", program_args.workcell, "workcell JSON (default data/workcells/PRODUCT.json)");
    program->add_option("--dialect", program_args.dialect, "inform or urscript")->capture_default_str();
    program->add_option("--out", program_args.out_dir, "directory for the program files");
    program->add_option("--date", program_args.date, "the ///DATE to write (default: now)");
    program->add_option("--rules", program_args.rules, "task-planning rule file");
    program->add_option("--check", program_args.check, "validate an INFORM .JBI file instead");
    program->add_flag("--json", program_args.json, "machine-readable cycle time");
    program->footer("Example: asmplan program data/products/punching_machine.json --plan plan.json --dialect inform --out jobs/");

    PlanArgs plan_args;
    auto* plan = app.add_subcommand("plan", "The whole pipeline: tools, sequence, task plan, robot program, cycle time");
    add_product_options(plan, plan_args.source);
    plan->add_option("--algo,-a", plan_args.algo, "sequencing algorithm")->capture_default_str();
    plan->add_option("--objective,-o", plan_args.objective, "objective spec; auto: song for a shell product, else lakshman")->capture_default_str();
    plan->add_option("--seed", plan_args.seed, "random seed")->capture_default_str()->check(seed_check);
    plan->add_flag("--select-tools", plan_args.select_tools, "choose grippers and tools with the CLIPS rules first");
    plan->add_option("--catalogue", plan_args.catalogue, "resource catalogue for --select-tools");
    plan->add_flag("--allow-unassigned", plan_args.allow_unassigned, "plan even if a part has no fitting resource");
    plan->add_option("--mu", plan_args.mu, "friction coefficient for --select-tools")->capture_default_str()->check(CLI::PositiveNumber);
    plan->add_option("--workcell", plan_args.workcell, "workcell JSON (default data/workcells/PRODUCT.json)");
    plan->add_option("--dialect", plan_args.dialect, "inform or urscript")->capture_default_str();
    plan->add_option("--out", plan_args.out_dir, "directory for the program files and taskplan.json");
    plan->add_option("--date", plan_args.date, "the ///DATE to write (default: now)");
    plan->add_flag("--save", plan_args.save, "save the plan (with its program) in the database given by --db");
    plan->add_flag("--json", plan_args.json, "machine-readable output");
    plan->footer("Example: asmplan plan --db build/asmplan.db --product punching_machine --select-tools --out jobs/");

    ReportArgs report_args;
    auto* report = app.add_subcommand("report", "A self-contained HTML report: product, graph, plan, cycle time, comparison");
    add_product_options(report, report_args.source);
    report->add_option("--plan", report_args.plan_file, "a JSON file with a sequence (solve --json or plan --json)");
    report->add_option("--compare", report_args.compare_file, "the JSON of `compare --json --history`");
    report->add_option("--objective,-o", report_args.objective, "objective spec (default: the plan's or comparison's)");
    report->add_option("--workcell", report_args.workcell, "workcell JSON for the task plan and cycle time");
    report->add_option("--out", report_args.out_file, "the HTML file to write")->required();
    report->footer("Example: asmplan report data/products/punching_machine.json --plan plan.json --out report.html");

    ReportArgs graph_args;
    auto* graph = app.add_subcommand("graph", "The precedence or liaison graph as Graphviz DOT or SVG");
    add_product_options(graph, graph_args.source);
    graph->add_option("--format", graph_args.format, "dot or svg")->capture_default_str();
    graph->add_option("--kind", graph_args.kind, "precedence or liaison")->capture_default_str();
    graph->add_option("--layout", graph_args.layout, "svg layout: auto (Graphviz if installed), graphviz or builtin")->capture_default_str();
    graph->add_option("--out", graph_args.out_file, "file to write (default: stdout)");
    graph->footer("Example: asmplan graph data/products/motor_drive.json --format svg --out motor.svg");

    auto* subassemblies = app.add_subcommand(
        "subassemblies", "Identify the axial and radial subassemblies of an enclosed-shell product (seeds/002)");
    add_product_options(subassemblies, source);
    subassemblies->add_flag("--json", json_out, "machine-readable output");
    std::string write_identified;
    subassemblies->add_option("--write", write_identified,
                              "write the product with the identified subassemblies (replacing its own) to this JSON file");
    subassemblies->footer("Example: asmplan subassemblies data/products/rocker_arm.json");

    bool built_relations = false;
    auto* relations = app.add_subcommand("relations", "The assembly relation matrix of an enclosed-shell product");
    add_product_options(relations, source);
    relations->add_flag("--built", built_relations, "show the matrix built from the model, not the given one");
    relations->add_flag("--json", json_out, "machine-readable output");
    relations->footer("Example: asmplan relations data/products/rocker_arm.json --built");

    DbArgs db_args;
    auto* db = app.add_subcommand("db", "The product and resource database (SQLite)");
    db->require_subcommand(1);
    db->footer("Example: asmplan db init plant.db && asmplan db import plant.db data/products/motor_drive.json --add-tools");
    auto* db_init = db->add_subcommand("init", "Create a new database");
    db_init->footer("Example: asmplan db init plant.db");
    db_init->add_option("FILE", db_args.file, "database file")->required();
    auto* db_import = db->add_subcommand("import", "Import a product JSON file (one transaction)");
    db_import->footer("Example: asmplan db import plant.db data/products/motor_drive.json --add-tools");
    db_import->add_option("FILE", db_args.file, "database file")->required();
    db_import->add_option("PRODUCT", db_args.input, "product JSON file")->required();
    db_import->add_flag("--replace", db_args.replace, "replace a product of the same name");
    db_import->add_flag("--add-tools", db_args.add_tools, "register unknown tool names as bare resources");
    auto* db_resources = db->add_subcommand("import-resources", "Import a resource catalogue (grippers and tools)");
    db_resources->footer("Example: asmplan db import-resources plant.db data/resources/catalogue.json");
    db_resources->add_option("FILE", db_args.file, "database file")->required();
    db_resources->add_option("CATALOGUE", db_args.input, "resource catalogue JSON file")->required();
    db_resources->add_flag("--replace", db_args.replace, "update resources of the same name");
    auto* db_workcell = db->add_subcommand("import-workcell", "Store the workcell layout a product is planned in");
    db_workcell->add_option("FILE", db_args.file, "database file")->required();
    db_workcell->add_option("NAME", db_args.name, "product name")->required();
    db_workcell->add_option("WORKCELL", db_args.input, "workcell JSON file")->required();
    db_workcell->footer("Example: asmplan db import-workcell plant.db punching_machine data/workcells/punching_machine.json");
    auto* db_export = db->add_subcommand("export", "Write a product as JSON (stdout, or --out)");
    db_export->footer("Example: asmplan db export plant.db motor_drive --out motor_drive.json");
    db_export->add_option("FILE", db_args.file, "database file")->required();
    db_export->add_option("NAME", db_args.name, "product name")->required();
    db_export->add_option("--out", db_args.out, "output file (written atomically)");
    auto* db_list = db->add_subcommand("list", "List the products");
    db_list->footer("Example: asmplan db list build/asmplan.db");
    db_list->add_option("FILE", db_args.file, "database file")->required();
    db_list->add_flag("--json", db_args.json, "machine-readable output");
    auto* db_show = db->add_subcommand("show", "Show one product's parts, tools and directions");
    db_show->footer("Example: asmplan db show build/asmplan.db punching_machine");
    db_show->add_option("FILE", db_args.file, "database file")->required();
    db_show->add_option("NAME", db_args.name, "product name")->required();
    db_show->add_flag("--json", db_args.json, "machine-readable output");
    auto* db_plans = db->add_subcommand("plans", "List and compare the saved plans of a product");
    db_plans->footer("Example: asmplan db plans build/asmplan.db punching_machine");
    db_plans->add_option("FILE", db_args.file, "database file")->required();
    db_plans->add_option("NAME", db_args.name, "product name")->required();
    db_plans->add_flag("--json", db_args.json, "machine-readable output");

    auto* algorithms = app.add_subcommand("algorithms", "List the algorithms, their parameters and papers");
    algorithms->add_flag("--json", json_out, "machine-readable output");
    algorithms->footer("Example: asmplan algorithms --json");
    auto* objectives_cmd = app.add_subcommand("objectives", "List the objective presets and their parameters");
    objectives_cmd->add_flag("--json", json_out, "machine-readable output");
    objectives_cmd->footer("Example: asmplan objectives");

    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        out << app.help(app.get_subcommands().empty() ? "" : app.get_subcommands().front()->get_name());
        return exit_ok;
    } catch (const CLI::CallForAllHelp&) {
        out << app.help("", CLI::AppFormatMode::All);
        return exit_ok;
    } catch (const CLI::ParseError& e) {
        err << "asmplan: " << e.what() << "\n";
        if (!app.get_subcommands().empty()) err << "Run 'asmplan " << app.get_subcommands().front()->get_name() << " --help' for usage.\n";
        else err << "Run 'asmplan --help' for usage.\n";
        return exit_bad_input;
    }
    try {
        if (check->parsed()) return cmd_check(source, json_out, out);
        if (eval->parsed()) return cmd_eval(source, sequence, objectives, json_out, out);
        if (db->parsed()) return cmd_db(db_args, db, out);
        if (subassemblies->parsed()) return cmd_subassemblies(source, json_out, write_identified, out);
        if (relations->parsed()) return cmd_relations(source, built_relations, json_out, out);
        if (select->parsed()) return cmd_select(select_args, out, err);
        if (taskplan->parsed()) return cmd_taskplan(taskplan_args, out);
        if (program->parsed()) return cmd_program(program_args, out);
        if (plan->parsed()) return cmd_plan(plan_args, out);
        if (report->parsed()) return cmd_report(report_args, out);
        if (graph->parsed()) return cmd_graph(graph_args, out);
        if (solve->parsed()) return cmd_solve(solve_args, out, err, terminal && !quiet);
        if (compare->parsed()) return cmd_compare(compare_args, out, err, terminal && !quiet);
        if (algorithms->parsed()) return cmd_algorithms(json_out, out);
        if (objectives_cmd->parsed()) return cmd_objectives(json_out, out);
    } catch (const InputError& e) {
        err << "asmplan: " << e.what() << "\n";
        return exit_bad_input;
    } catch (const NoPlan& e) {
        err << "asmplan: " << e.what();
        return exit_no_plan;
    }
    return exit_bad_input;
}

}  // namespace asmplan
