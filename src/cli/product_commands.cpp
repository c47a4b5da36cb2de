// check, eval, report, graph: the commands that look at a product.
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

namespace asmplan::cli {

using nlohmann::json;

namespace {

bool graphviz_available() { return std::system("command -v dot >/dev/null 2>&1") == 0; }

std::string run_graphviz(const std::string& dot) {
    const auto dir = std::filesystem::temp_directory_path();
    const std::string in = (dir / fmt::format("asmplan_{}.dot", ::getpid())).string();
    const std::string svg = in + ".svg";
    write_text_file_atomic(in, dot);
    const int rc = std::system(fmt::format("dot -Tsvg '{}' -o '{}' 2>/dev/null", in, svg).c_str());
    std::string text;
    if (rc == 0) text = read_text_file(svg);
    std::filesystem::remove(in);
    std::filesystem::remove(svg);
    if (rc != 0) throw IoError("graphviz `dot` failed on the generated graph");
    return text;
}

}  // namespace

int cmd_check(const ProductSource& source, bool as_json, std::ostream& out) {
    Product product = read_source(source);
    const std::string path = product.source;
    const ValidationReport report = validate(product);
    const Problem pb = compile_problem(product);
    const FeasibilityReport feasible = find_feasible_sequence(pb);
    int edges = 0;
    for (const auto& row : product.precedence)
        for (int v : row) edges += v;
    if (as_json) {
        json j;
        j["file"] = path;
        j["product"] = product.name;
        j["parts"] = product.size();
        j["precedence_relations"] = edges;
        j["interference"] = pb.has_interference;
        j["tools"] = pb.tool_names;
        j["feasible"] = feasible.witness.has_value();
        if (feasible.witness) j["witness"] = ids_from_sequence(*feasible.witness);
        else j["reason"] = feasible.reason;
        json issues = json::array();
        for (const auto& i : report.issues)
            issues.push_back({{"severity", i.severity == ValidationIssue::Severity::Error ? "error" : "warning"},
                              {"field", i.field},
                              {"message", i.message}});
        j["issues"] = issues;
        out << j.dump(2) << "\n";
    } else {
        out << fmt::format("{}: product '{}', {} parts, {} precedence relations, {} tools, {}\n", path, product.name,
                           product.size(), edges, pb.tool_names.size(),
                           pb.is_shell() ? "enclosed shell (seeds/002 relation model)" : pb.has_interference ? "interference matrices given" : "precedence only");
        out << report.format(path);
        if (feasible.witness) out << fmt::format("ok: a feasible sequence exists, e.g. {}\n", join_ids(*feasible.witness));
        else out << fmt::format("{}: error: {}\n", path, feasible.reason);
    }
    return feasible.witness ? exit_ok : exit_bad_input;
}

int cmd_eval(const ProductSource& path, const std::string& sequence_text, const std::vector<std::string>& objectives,
             bool as_json, std::ostream& out) {
    const auto loaded = load(path);
    const Problem& pb = loaded->problem;
    const std::vector<int> seq = sequence_from_ids(pb, parse_sequence(sequence_text));
    const Metrics m = evaluate(pb, seq, true);
    std::vector<std::string> specs = objectives;
    if (specs.empty())
        for (const auto& p : objective_presets()) specs.push_back(p.id);
    json values = json::array();
    TextTable t({"objective", "value", "sense", "formula"});
    for (const auto& spec : specs) {
        const Objective o = make_objective(spec, pb);
        const double v = o.value(m);
        values.push_back({{"id", o.id}, {"spec", o.spec}, {"value", v}, {"formula", o.formula},
                          {"sense", o.sense == Sense::Minimize ? "minimize" : "maximize"}});
        t.add({o.spec, fmt::format("{:.6f}", v), o.sense == Sense::Minimize ? "min" : "max", o.formula});
    }
    if (as_json) {
        json j;
        j["product"] = loaded->product.name;
        j["sequence"] = ids_from_sequence(seq);
        j["metrics"] = metrics_to_json(pb, m);
        j["objectives"] = values;
        out << j.dump(2) << "\n";
    } else {
        out << fmt::format("product '{}', sequence {}\n\n", loaded->product.name, join_ids(seq));
        out << metrics_table(pb, m) << "\n" << t.render();
    }
    return exit_ok;
}

int cmd_report(const ReportArgs& a, std::ostream& out) {
    if (a.out_file.empty()) throw UsageError("--out FILE is required");
    const auto loaded = load(a.source);
    const Problem& pb = loaded->problem;
    ReportInput in;
    in.product = &loaded->product;
    in.problem = &pb;
    std::string spec = a.objective;
    if (!a.compare_file.empty()) {
        in.comparison = parse_json_text(read_text_file(a.compare_file), a.compare_file);
        if (!in.comparison->contains("summaries") || !in.comparison->contains("runs"))
            throw ValidationError(fmt::format("{}: not the output of `asmplan compare --json` (summaries, runs missing)", a.compare_file));
        if (spec.empty() && (*in.comparison)["objective"].contains("spec")) spec = (*in.comparison)["objective"]["spec"];
    }
    if (!a.plan_file.empty()) {
        in.sequence = sequence_from_ids(pb, sequence_argument("", a.plan_file));
        const json plan = parse_json_text(read_text_file(a.plan_file), a.plan_file);
        if (spec.empty() && plan.contains("objective") && plan["objective"].is_object() && plan["objective"].contains("spec"))
            spec = plan["objective"]["spec"];
    }
    if (spec.empty()) spec = "lakshman";
    in.objective = make_objective(spec, pb);
    if (!in.sequence && !in.comparison) {
        const SolveResult r = run_solver("exact", pb, *in.objective, StopCondition{}, SolverOptions{});
        if (!r.best.empty()) in.sequence = r.best;
    }
    try {
        in.workcell = workcell_for(loaded->product, a.workcell, a.source);
    } catch (const UsageError&) {
        // No layout for this product: the report leaves out the task plan and cycle time.
    }
    write_text_file_atomic(a.out_file, html_report(in));
    out << fmt::format("wrote {}\n", a.out_file);
    return exit_ok;
}

int cmd_graph(const ReportArgs& a, std::ostream& out) {
    const auto loaded = load(a.source);
    GraphKind kind;
    if (a.kind == "precedence") kind = GraphKind::Precedence;
    else if (a.kind == "liaison") kind = GraphKind::Liaison;
    else throw UsageError(fmt::format("--kind '{}' must be precedence or liaison", a.kind));
    if (kind == GraphKind::Liaison && loaded->product.contact.empty())
        throw ValidationError(fmt::format("{}: contact: the product has no contact (liaison) matrix", loaded->product.source));
    std::string text;
    if (a.format == "dot") {
        text = graph_dot(loaded->product, loaded->problem, kind);
    } else if (a.format == "svg") {
        const bool use_dot = a.layout == "graphviz" || (a.layout == "auto" && graphviz_available());
        if (a.layout == "graphviz" && !graphviz_available()) throw UsageError("--layout graphviz: `dot` is not installed (Debian package graphviz)");
        if (a.layout != "auto" && a.layout != "graphviz" && a.layout != "builtin")
            throw UsageError(fmt::format("--layout '{}' must be auto, graphviz or builtin", a.layout));
        text = use_dot ? run_graphviz(graph_dot(loaded->product, loaded->problem, kind))
                       : graph_svg(loaded->product, loaded->problem, kind);
    } else {
        throw UsageError(fmt::format("--format '{}' must be dot or svg", a.format));
    }
    if (a.out_file.empty()) out << text;
    else {
        write_text_file_atomic(a.out_file, text);
        out << fmt::format("wrote {}\n", a.out_file);
    }
    return exit_ok;
}

}  // namespace asmplan::cli
