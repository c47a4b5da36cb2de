// SPDX-License-Identifier: Apache-2.0
#include "cli/common.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "planning/report.hpp"
#include "planning/shell_views.hpp"
#include "util/errors.hpp"
#include "util/file.hpp"
#include "util/text_table.hpp"

namespace asmplan::cli {

using nlohmann::json;

const std::function<int()>* CommandTable::parsed(const CLI::App& app) const {
    const std::function<int()>* found = nullptr;
    const CLI::App* level = &app;
    while (level) {
        const CLI::App* next = nullptr;
        for (const CLI::App* sub : level->get_subcommands()) {
            if (const auto it = actions_.find(sub); it != actions_.end()) found = &it->second;
            next = sub;
        }
        level = next;
    }
    return found;
}

std::string option_spelling(const std::string& field) {
    static const std::map<std::string, std::string> options{
        {"path", "a PRODUCT file"}, {"name", "--product"}, {"algorithms", "--algos"}, {"params", "--param"}};
    if (const auto it = options.find(field); it != options.end()) return it->second;
    std::string option = "--" + field;
    std::replace(option.begin(), option.end(), '_', '-');
    return option;
}

void add_product_options(CLI::App* cmd, ProductSource& source) {
    cmd->add_option("PRODUCT", source.path,
                    "product file (JSON, STEP or TSPLIB .sop), or the name of a bundled case study such as punching_machine; "
                    "or use --db and --product");
    cmd->add_option("--db", source.db, "product database (an SQLite file, or a postgresql:// URI) instead of a JSON file");
    cmd->add_option("--product", source.name, "product name in the database given by --db");
}

void add_tool_options(CLI::App* cmd, ToolArgs& tools, bool with_rules) {
    cmd->add_flag("--select-tools", tools.select, "choose grippers and tools with the CLIPS rules first");
    cmd->add_option("--catalogue", tools.catalogue, "resource catalogue for --select-tools");
    if (with_rules) cmd->add_option("--rules", tools.request.rules, "rule file for --select-tools (default rules/resource-selection.clp)");
    cmd->add_flag("--allow-unassigned", tools.request.allow_unassigned, "plan even if a part has no fitting resource");
    cmd->add_option("--mu", tools.request.mu, "for --select-tools: " + describe_mu())->check(positive_validator());
}

void add_sequence_options(CLI::App* cmd, SequenceArgs& sequence) {
    cmd->add_option("--sequence,-s", sequence.sequence, "comma-separated part ids");
    cmd->add_option("--plan", sequence.plan_file, "a JSON file with a sequence (e.g. from solve --json)");
}

void add_output_options(CLI::App* cmd, OutputArgs& output, const std::string& out_help) {
    cmd->add_option("--workcell", output.workcell, "workcell JSON (default data/workcells/PRODUCT.json)");
    cmd->add_option("--dialect", output.dialect, describe_default_dialect());
    cmd->add_option("--out,-o", output.out_dir, out_help);
    cmd->add_option("--date", output.date, "the ///DATE to write (default: now)");
    cmd->add_flag(
        "--check-collisions", output.check_collisions,
        "check every motion against the cell in 3D (robot links, tool, scene), re-plan a colliding joint move around what it "
        "hits; a program that still collides is refused (exit 1)");
    cmd->add_option("--motion-seed", output.motion_seed, "seed of the motion planner of --check-collisions")
        ->capture_default_str()
        ->check(seed_validator());
}

namespace {

// A decimal that fits in 64 unsigned bits: CLI11 would wrap "-1" and clamp 2^64.
bool unsigned_64(const std::string& text) {
    if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos) return false;
    return text.size() < 20 || text <= "18446744073709551615";
}

std::string shown(const std::string& text) { return text.size() > 40 ? text.substr(0, 40) + "..." : text; }

// A finite number in [low, high] (low excluded when `open_low`); the name is what --help shows.
CLI::Validator finite_in(double low, bool open_low, double high, const std::string& name) {
    return CLI::Validator(
        [=](std::string& text) {
            double v = 0;
            std::size_t used = 0;
            try {
                v = std::stod(text, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != text.size() || !std::isfinite(v) || v < low || (open_low && v == low) || v > high)
                return fmt::format("expected a finite number {} {:g} and at most {:g}; got {}", open_low ? "above" : "of at least", low,
                                   high, shown(text));
            return std::string();
        },
        name);
}

}  // namespace

const CLI::Validator& seed_validator() {
    static const CLI::Validator check(
        [](std::string& text) {
            return unsigned_64(text) ? std::string() : "a seed is an integer in [0, 2^64-1]; got " + shown(text);
        },
        "SEED");
    return check;
}

const CLI::Validator& count_validator() {
    // No name: --help shows the option's type alone, as before.
    static const CLI::Validator check(
        [](std::string& text) {
            return unsigned_64(text) ? std::string() : "expected a count in [0, 2^64-1]; got " + shown(text);
        },
        "");
    return check;
}

const CLI::Validator& seconds_validator() {
    static const CLI::Validator check = finite_in(0, false, max_time_limit_seconds, "NONNEGATIVE");
    return check;
}

const CLI::Validator& positive_validator() {
    static const CLI::Validator check = finite_in(0, true, max_mu, "POSITIVE");
    return check;
}

CheckedProduct load(const ProductSource& source, std::shared_ptr<const CadAssembly>* geometry) {
    return check_product(read_product(source, geometry));
}

std::vector<int> parse_sequence(const std::string& text) {
    std::vector<int> ids;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        try {
            std::size_t used = 0;
            ids.push_back(std::stoi(item, &used));
            if (used != item.size()) throw std::invalid_argument(item);
        } catch (const std::exception&) {
            throw UsageError(fmt::format("--sequence: '{}' is not a part id", item));
        }
    }
    return ids;
}

std::vector<int> sequence_argument(const SequenceArgs& args) {
    if (!args.sequence.empty() && !args.plan_file.empty()) throw UsageError("give --sequence or --plan, not both");
    if (!args.sequence.empty()) return parse_sequence(args.sequence);
    if (args.plan_file.empty())
        throw UsageError("no sequence: pass --sequence 1,2,... or --plan FILE (the JSON of `solve --json`)");
    return read_plan_file(args.plan_file).sequence;
}

std::string join_ids(const std::vector<int>& seq) { return fmt::format("{}", fmt::join(ids_from_sequence(seq), ",")); }

std::string ranking_table(const SolveResult& r) {
    TextTable t({"rank", "value", "direction", "tool", "operation", "stability", "travel", "sequence"});
    for (std::size_t k = 0; k < r.ranked.size(); ++k) {
        const RankedSequence& s = r.ranked[k];
        t.add({std::to_string(k + 1), fmt::format("{:.6g}", s.value), std::to_string(s.metrics.direction_changes),
               std::to_string(s.metrics.tool_changes), std::to_string(s.metrics.operation_changes),
               std::to_string(s.metrics.stability_index), fmt::format("{:.6g}", s.metrics.travel), join_ids(s.sequence)});
    }
    const std::string what = describe_ranking(r.exact.has_value(), r.ranking_proven);
    return fmt::format("{} best sequences, {}:\n{}", r.ranked.size(), what, t.render());
}

std::string metrics_table(const Problem& pb, const Metrics& m) {
    const bool shell = pb.is_shell();
    TextTable t(shell ? std::vector<std::string>{"step", "part", "name", "direction", "free", "changes", "feasible"}
                      : std::vector<std::string>{"step", "part", "name", "direction", "tool", "operation", "changes",
                                                 "feasible"});
    std::vector<std::string> blocked;
    PartSet assembled = pb.empty_set();
    for (std::size_t k = 0; k < m.steps.size(); ++k) {
        const StepChoice& s = m.steps[k];
        std::vector<std::string> changes;
        if (s.direction_change) changes.push_back("direction");
        if (s.tool_change) changes.push_back("tool");
        if (s.operation_change) changes.push_back("operation");
        std::string feasible = s.feasible ? "yes" : "no";
        if (s.missing_predecessors) feasible += fmt::format(" ({} missing)", s.missing_predecessors);
        const int index = s.part - 1;
        if (shell) {
            if (!s.feasible) blocked.push_back(fmt::format("step {}: part {} {}", k + 1, s.part, explain_blocked_step(pb, s, assembled)));
            assembled.insert(index);
            t.add({std::to_string(k + 1), std::to_string(s.part), pb.product->part(s.part).name, step_direction_notation(pb, s, k == 0),
                   step_free_notation(pb, s, k == 0),
                   fmt::format("{}", fmt::join(changes, "+")), feasible});
            continue;
        }
        t.add({std::to_string(k + 1), std::to_string(s.part), pb.product->part(s.part).name,
               std::string(to_string(s.direction)),
               s.tool >= 0 ? pb.tool_names[static_cast<std::size_t>(s.tool)] : "-", pb.product->part(s.part).operation,
               fmt::format("{}", fmt::join(changes, "+")), feasible});
    }
    std::string out = t.render();
    if (!blocked.empty()) out += fmt::format("\n{}\n", fmt::join(blocked, "\n"));
    out += fmt::format(
        "\ndirection changes {}, tool changes {}, operation changes {}, stability index {}, base first {}, "
        "violations {}, feasible prefix {}/{}, separations {}{}, {}\n",
        m.direction_changes, m.tool_changes, m.operation_changes, m.stability_index, m.base_first ? "yes" : "no",
        m.violations, m.feasible_prefix, m.n, m.separations, pb.has_transition ? fmt::format(", travel {:.4g}", m.travel) : "",
        m.feasible ? "feasible" : "INFEASIBLE");
    if (shell) out += fmt::format("redirections D {}, separations G {} (Song et al. 2014 eq. 5)\n", m.direction_changes, m.separations);
    return out;
}

void write_json_output(const std::string& path, const nlohmann::json& result, bool json_on_stdout, std::ostream& out) {
    if (path.empty()) return;
    write_text_file_atomic(path, result.dump(2) + "\n");
    if (!json_on_stdout) out << fmt::format("wrote {}\n", path);
}

std::vector<std::string> write_files(const std::string& dir, const std::vector<ProgramFile>& files, std::ostream& out,
                                     const std::vector<NamedText>& extra) {
    std::vector<NamedText> set;
    set.reserve(files.size() + extra.size());
    for (const auto& f : files) set.push_back({f.name, f.content});
    set.insert(set.end(), extra.begin(), extra.end());
    std::vector<std::string> written = write_file_set_atomic(dir, set);
    for (const auto& path : written) out << fmt::format("wrote {}\n", path);
    return written;
}


}  // namespace asmplan::cli
