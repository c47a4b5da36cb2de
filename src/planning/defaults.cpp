// SPDX-License-Identifier: Apache-2.0
#include "planning/defaults.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "io/sop.hpp"
#include "kbs/resource_selection.hpp"

namespace asmplan {

AlgorithmChoice resolve_algorithm(const std::string& id, const Problem& problem, const StopCondition& stop) {
    AlgorithmChoice choice{id, stop, ""};
    if (id != "auto") return choice;
    if (problem.n <= auto_exact_parts) {
        choice.algorithm = "exact";
        choice.note = fmt::format("auto: the exact DP ({} parts, at most {})", problem.n, auto_exact_parts);
        return choice;
    }
    choice.algorithm = auto_heuristic;
    const bool limited = stop.limited();
    if (!limited) choice.stop.max_seconds = auto_heuristic_seconds;
    choice.note = fmt::format("auto: {} ({} parts, beyond the exact DP's {}){}", auto_heuristic, problem.n, auto_exact_parts,
                              limited ? "" : fmt::format(" for {:g} s, as no limit was set", auto_heuristic_seconds));
    return choice;
}

std::string describe_auto_algorithm() {
    return fmt::format("auto: exact up to {} parts, {} beyond (for {:g} s unless a limit is set)", auto_exact_parts,
                       auto_heuristic, auto_heuristic_seconds);
}

AlgorithmChoice resolve_pareto_algorithm(const std::string& id, const Problem& problem, const std::vector<Criterion>& criteria,
                                         const StopCondition& stop) {
    AlgorithmChoice choice{id, stop, ""};
    if (id != "auto") return choice;
    const auto not_a_step_sum =
        std::find_if(criteria.begin(), criteria.end(), [](Criterion c) { return !criterion_info(c).step_sum; });
    if (problem.n <= auto_exact_parts && not_a_step_sum == criteria.end()) {
        choice.algorithm = "exact";
        choice.note = fmt::format("auto: the exact front ({} parts, at most {})", problem.n, auto_exact_parts);
        return choice;
    }
    choice.algorithm = "nsga2";
    const bool limited = stop.limited();
    if (!limited) choice.stop.max_seconds = auto_heuristic_seconds;
    const std::string why = not_a_step_sum != criteria.end()
                                ? fmt::format("'{}' is not a sum of step terms", criterion_info(*not_a_step_sum).name)
                                : fmt::format("{} parts, beyond the exact front's {}", problem.n, auto_exact_parts);
    choice.note = fmt::format("auto: nsga2 ({}){}", why,
                              limited ? "" : fmt::format(" for {:g} s, as no limit was set", auto_heuristic_seconds));
    return choice;
}

std::string describe_auto_pareto() {
    return fmt::format(
        "auto: the exact front up to {} parts when every criterion is a step sum, nsga2 otherwise (for {:g} s unless a "
        "limit is set)",
        auto_exact_parts, auto_heuristic_seconds);
}

std::string resolve_objective_spec(const std::string& spec, const Problem& problem) {
    if (spec != "auto") return spec;
    if (is_sop_product(*problem.product)) return sop_objective;
    return problem.is_shell() ? "song" : "lakshman";
}

std::string describe_auto_objective() {
    return "auto: the TSPLIB path cost for a .sop instance, song for an enclosed-shell product, else lakshman";
}

double default_mu() { return SelectionOptions{}.mu; }

std::string describe_mu() { return fmt::format("friction coefficient of the grip-force rule m g / (2 mu), default {:g}", default_mu()); }

std::string describe_default_dialect() {
    return "inform (Yaskawa), urscript (Universal Robots) or krl (KUKA); default: the one the cell's arm speaks "
           "(inform for a cell without an arm)";
}

std::string describe_compare_algorithms() {
    return fmt::format("default {} (Mishra and Deb 2017 Table 2)", fmt::join(compare_default_algorithms, ","));
}

std::string describe_serve_seconds(double max_seconds) {
    return fmt::format("search time of a job, default {:g} s, at most {:g} s", serve_default_seconds, max_seconds);
}

}  // namespace asmplan
