// SPDX-License-Identifier: Apache-2.0
#include "constraints/feasibility.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace asmplan {

namespace {

// A long list of ids in a message: its first ones and how many there are.
std::string id_list(const std::vector<int>& parts, std::size_t shown = 8) {
    std::vector<int> ids;
    for (std::size_t k = 0; k < std::min(shown, parts.size()); ++k) ids.push_back(parts[k] + 1);
    std::string text = fmt::format("{}", fmt::join(ids, ", "));
    if (parts.size() > shown) text += fmt::format(" and {} more", parts.size() - shown);
    return text;
}

}  // namespace

std::string explain_core(const BlockingCore& core) {
    // A core of thousands of parts would fill a terminal: the first ones say enough here, and
    // `check --json` lists every one.
    constexpr std::size_t shown_parts = 12;
    std::vector<int> ids;
    for (const CorePart& c : core.parts) ids.push_back(c.part);
    std::vector<std::string> why;
    for (std::size_t k = 0; k < std::min(shown_parts, core.parts.size()); ++k) {
        const CorePart& c = core.parts[k];
        std::vector<std::string> held;
        if (!c.needed_by.empty()) held.push_back(fmt::format("must go in before {}", id_list(c.needed_by)));
        std::vector<std::string> dirs;
        for (const auto& [d, hits] : c.blocked)
            if (!hits.empty()) dirs.push_back(fmt::format("{} by {}", to_string(d), id_list(hits)));
        if (!dirs.empty()) held.push_back(fmt::format("collides along {}", fmt::join(dirs, ", ")));
        if (c.blocked.empty()) held.push_back("has no candidate direction");
        why.push_back(fmt::format("part {} {}", c.part + 1, fmt::join(held, " and ")));
    }
    if (core.parts.size() > shown_parts) why.push_back(fmt::format("... ({} parts in all)", core.parts.size()));
    return fmt::format("no feasible sequence: part{} {} cannot all go in (whichever of them went in last could not, "
                       "whatever else is assembled): {}",
                       core.parts.size() == 1 ? "" : "s", id_list(ids, shown_parts), fmt::join(why, "; "));
}

FeasibilityReport find_feasible_sequence(const Problem& pb) {
    Disassembly whole = disassemble(pb, pb.empty_set());
    FeasibilityReport report;
    if (whole.completable()) {
        report.witness = std::move(whole.completion);
        return report;
    }
    report.core = blocking_core(pb, whole.stuck);
    report.reason = explain_core(report.core);
    return report;
}

const std::optional<std::vector<int>>& find_witness(const Problem& pb) {
    WitnessCache& cache = *pb.witness_cache;
    std::call_once(cache.once, [&] {
        Disassembly whole = disassemble(pb, pb.empty_set());
        if (whole.completable()) cache.witness = std::move(whole.completion);
    });
    return cache.witness;
}

void remember_witness(const Problem& pb, const std::vector<int>& witness) {
    WitnessCache& cache = *pb.witness_cache;
    std::call_once(cache.once, [&] { cache.witness = witness; });
}

}  // namespace asmplan
