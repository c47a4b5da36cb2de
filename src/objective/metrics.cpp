#include "objective/metrics.hpp"

#include <fmt/format.h>

#include "constraints/frontier.hpp"
#include "util/errors.hpp"

namespace asmplan {

std::vector<int> sequence_from_ids(const Problem& problem, const std::vector<int>& ids) {
    if (static_cast<int>(ids.size()) != problem.n)
        throw UsageError(fmt::format("sequence has {} parts; the product has {}", ids.size(), problem.n));
    std::vector<int> seq;
    std::vector<char> seen(static_cast<std::size_t>(problem.n), 0);
    for (std::size_t k = 0; k < ids.size(); ++k) {
        const int id = ids[k];
        if (id < 1 || id > problem.n)
            throw UsageError(fmt::format("sequence position {}: part {} does not exist (1..{})", k + 1, id, problem.n));
        if (seen[static_cast<std::size_t>(id - 1)])
            throw UsageError(fmt::format("sequence position {}: part {} appears twice", k + 1, id));
        seen[static_cast<std::size_t>(id - 1)] = 1;
        seq.push_back(id - 1);
    }
    return seq;
}

std::vector<int> ids_from_sequence(const std::vector<int>& sequence) {
    std::vector<int> ids;
    ids.reserve(sequence.size());
    for (int p : sequence) ids.push_back(p + 1);
    return ids;
}

Metrics evaluate(const Problem& pb, const std::vector<int>& seq, bool with_steps) {
    Metrics m;
    m.n = pb.n;
    Frontier frontier(pb);
    std::uint8_t dir_run = 0;
    std::uint64_t tool_run = 0;
    bool prefix_open = true;
    // A run's common choice is known only at its end; remember each step's run and each run's
    // final intersection, then fill the choices in.
    std::vector<std::uint8_t> dir_runs;
    std::vector<std::uint64_t> tool_runs;
    if (with_steps) m.steps.resize(seq.size());
    for (std::size_t k = 0; k < seq.size(); ++k) {
        const int p = seq[k];
        const auto pi = static_cast<std::size_t>(p);
        const int missing = frontier.missing_predecessors(p);
        std::uint8_t dirs = frontier.free_directions(p);
        const bool collision = dirs == 0;
        if (collision) dirs = pb.direction_mask[pi];  // keep counting as if it could go in
        const bool step_feasible = missing == 0 && !collision;
        m.violations += missing + (collision ? 1 : 0);
        if (prefix_open && step_feasible) ++m.feasible_prefix;
        else prefix_open = false;
        const bool dchange = advance_run(dir_run, dirs);
        const bool tchange = advance_run(tool_run, pb.tool_mask[pi]);
        m.direction_changes += dchange;
        m.tool_changes += tchange;
        bool ochange = false;
        if (k > 0) {
            const int last = seq[k - 1];
            const auto li = static_cast<std::size_t>(last);
            ochange = pb.operation[li] != pb.operation[pi];
            m.operation_changes += ochange;
            m.stability_index += pb.stability[li][pi];
            m.travel += pb.transition[li][pi];
            if (!pb.subassembly_mask.empty()) m.separations += pb.separation(last, p, frontier.assembled());
        }
        frontier.add(p);
        if (with_steps) {
            if (k == 0 || dchange) dir_runs.push_back(0);
            if (k == 0 || tchange) tool_runs.push_back(0);
            dir_runs.back() = dir_run;
            tool_runs.back() = tool_run;
            StepChoice& s = m.steps[k];
            s.part = p + 1;
            s.free_directions = collision ? std::uint8_t{0} : dirs;
            s.feasible = step_feasible;
            s.missing_predecessors = missing;
            s.direction_change = dchange;
            s.tool_change = tchange;
            s.operation_change = ochange;
        }
    }
    if (with_steps) {
        std::size_t dir_index = 0, tool_index = 0;
        for (std::size_t k = 0; k < seq.size(); ++k) {
            StepChoice& s = m.steps[k];
            if (k > 0 && s.direction_change) ++dir_index;
            if (k > 0 && s.tool_change) ++tool_index;
            s.direction = first_direction(dir_runs[dir_index]);
            const bool has_tools = !pb.product->parts[static_cast<std::size_t>(seq[k])].tools.empty();
            s.tool = has_tools ? std::countr_zero(tool_runs[tool_index]) : -1;
        }
    }
    m.base_first = (pb.base >= 0 && !seq.empty() && seq.front() == pb.base) ? 1 : 0;
    m.feasible = m.feasible_prefix == pb.n;
    return m;
}

}  // namespace asmplan
