// SPDX-License-Identifier: Apache-2.0
#include "constraints/problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "constraints/shell.hpp"
#include "util/errors.hpp"

namespace asmplan {

namespace {

PartMask narrow(const PartSet& s) { return s.word(0); }

std::vector<PartMask> narrow(const std::vector<PartSet>& sets) {
    std::vector<PartMask> out;
    out.reserve(sets.size());
    for (const PartSet& s : sets) out.push_back(narrow(s));
    return out;
}

}  // namespace

std::vector<int> topological_order(const Problem& pb) {
    std::vector<int> missing = pb.predecessor_count;
    std::vector<int> order;
    order.reserve(static_cast<std::size_t>(pb.n));
    for (int i = 0; i < pb.n; ++i)
        if (missing[static_cast<std::size_t>(i)] == 0) order.push_back(i);
    for (std::size_t k = 0; k < order.size(); ++k)
        for (int s : pb.successors[static_cast<std::size_t>(order[k])])
            if (--missing[static_cast<std::size_t>(s)] == 0) order.push_back(s);
    return order;
}

std::vector<PartSet> ancestor_sets(const Problem& pb) {
    std::vector<PartSet> ancestors(static_cast<std::size_t>(pb.n), pb.empty_set());
    for (int i : topological_order(pb)) {
        PartSet& a = ancestors[static_cast<std::size_t>(i)];
        pb.predecessors[static_cast<std::size_t>(i)].for_each([&](int j) {
            a |= ancestors[static_cast<std::size_t>(j)];
            a.insert(j);
        });
    }
    return ancestors;
}

void index_part_sets(Problem& pb) {
    const auto n = static_cast<std::size_t>(pb.n);
    pb.successors.assign(n, {});
    pb.predecessor_count.assign(n, 0);
    for (std::size_t q = 0; q < n; ++q) pb.predecessor_count[q] = pb.predecessors[q].count();
    for (std::size_t q = 0; q < n; ++q)
        pb.predecessors[q].for_each([&](int p) { pb.successors[static_cast<std::size_t>(p)].push_back(static_cast<int>(q)); });
    pb.obstructs.assign(n, {});
    std::vector<std::uint8_t> directions(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::fill(directions.begin(), directions.end(), std::uint8_t{0});
        for (std::size_t d = 0; d < pb.blockers.size(); ++d)
            pb.blockers[d][i].for_each([&](int q) { directions[static_cast<std::size_t>(q)] |= static_cast<std::uint8_t>(1u << d); });
        for (std::size_t q = 0; q < n; ++q)
            if (directions[q]) pb.obstructs[q].emplace_back(static_cast<int>(i), directions[q]);
    }
    pb.narrow = NarrowSets{};
    if (pb.n > 64) return;
    pb.narrow.predecessors = narrow(pb.predecessors);
    pb.narrow.successors.assign(n, 0);
    for (std::size_t q = 0; q < n; ++q)
        for (int p : pb.successors[q]) pb.narrow.successors[q] |= bit_of(p);
    for (std::size_t d = 0; d < pb.blockers.size(); ++d) pb.narrow.blockers[d] = narrow(pb.blockers[d]);
    pb.narrow.subassembly_mask = narrow(pb.subassembly_mask);
    pb.narrow.all = narrow(pb.all);
}

Problem compile_problem(const Product& product) {
    Problem pb;
    pb.product = std::make_shared<const Product>(product);
    pb.n = product.size();
    const auto n = static_cast<std::size_t>(pb.n);
    pb.all = PartSet::full(pb.n);
    pb.predecessors.assign(n, pb.empty_set());
    pb.direction_mask.assign(n, 0);
    pb.tool_mask.assign(n, 0);
    pb.operation.assign(n, 0);
    pb.subassembly_of.assign(n, -1);
    std::map<std::string, int> tool_ids, op_ids;
    for (std::size_t i = 0; i < n; ++i) {
        const Part& part = product.parts[i];
        for (std::size_t j = 0; j < n; ++j)
            if (product.precedence[i][j]) pb.predecessors[i].insert(static_cast<int>(j));
        if (part.directions.empty()) {
            pb.direction_mask[i] = all_directions_mask;
        } else {
            for (Direction d : part.directions) pb.direction_mask[i] |= direction_bit(d);
        }
        for (const std::string& t : part.tools) {
            auto [it, inserted] = tool_ids.emplace(t, static_cast<int>(pb.tool_names.size()));
            if (inserted) pb.tool_names.push_back(t);
            pb.tool_mask[i] |= std::uint64_t{1} << it->second;
        }
        auto [op, inserted] = op_ids.emplace(part.operation, static_cast<int>(pb.operation_names.size()));
        if (inserted) pb.operation_names.push_back(part.operation);
        pb.operation[i] = op->second;
        if (part.base) pb.base = static_cast<int>(i);
    }
    // A part without tool data matches any tool, so it never forces a change.
    const std::uint64_t any_tool = pb.tool_names.empty()   ? 1
                                   : pb.tool_names.size() >= 64 ? ~std::uint64_t{0}
                                                                : (std::uint64_t{1} << pb.tool_names.size()) - 1;
    for (std::size_t i = 0; i < n; ++i)
        if (pb.tool_mask[i] == 0) pb.tool_mask[i] = any_tool;
    pb.stability = product.stability;
    for (const auto& row : pb.stability)
        for (int v : row) pb.max_stability = std::max(pb.max_stability, v);
    pb.transition.assign(n, std::vector<double>(n, 0.0));
    if (product.transition_cost) {
        pb.transition = *product.transition_cost;
        pb.has_transition = true;
    }
    for (auto& b : pb.blockers) b.assign(n, pb.empty_set());
    for (const auto& [d, m] : product.interference) {
        pb.has_interference = true;
        auto& blockers = pb.blockers[static_cast<std::size_t>(d)];
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j)
                if (m[i][j]) blockers[i].insert(static_cast<int>(j));
    }
    // A direction without a matrix is treated as free when other matrices exist: a file that
    // gives only some directions states that the others do not collide.
    pb.subassemblies = product.subassemblies;
    if (product.shell) compile_shell(product, pb);
    for (std::size_t s = 0; s < pb.subassemblies.size(); ++s) {
        PartSet members = pb.empty_set();
        for (int id : pb.subassemblies[s].parts) {
            pb.subassembly_of[static_cast<std::size_t>(id - 1)] = static_cast<int>(s);
            members.insert(id - 1);
        }
        pb.subassembly_mask.push_back(members);
    }
    index_part_sets(pb);
    return pb;
}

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

}  // namespace asmplan
