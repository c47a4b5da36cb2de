// SPDX-License-Identifier: Apache-2.0
#include "objective/metrics.hpp"

#include "constraints/frontier.hpp"

namespace asmplan {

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
