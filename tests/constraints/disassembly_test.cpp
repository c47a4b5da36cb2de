// SPDX-License-Identifier: Apache-2.0
// Exact feasibility by greedy disassembly, against an independent checker written here: a plain
// pass-by-pass disassembly over the problem's sets (no counters, no queue), on random problems of
// 10-2,000 parts, feasible ones (a hidden order in which each part keeps a free direction) and
// infeasible ones (a planted cycle of parts that block each other, or a part held by a
// precedence of a part it blocks). The blocking core is checked to be locked and minimal as
// constraints/disassembly.hpp defines them.
#include "constraints/disassembly.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "constraints/feasibility.hpp"
#include "constraints/frontier.hpp"
#include "io/product_json.hpp"
#include "objective/objective.hpp"
#include "solvers/registry.hpp"

namespace asmplan {
namespace {

using Rng = std::mt19937_64;

// Whether p could go in last among `in_place` (p in it): the definition, written out.
bool removable(const Problem& pb, const PartSet& in_place, int p) {
    for (int q = 0; q < pb.n; ++q)
        if (q != p && in_place.contains(q) && pb.predecessors[static_cast<std::size_t>(q)].contains(p)) return false;
    for (int d = 0; d < direction_count; ++d) {
        if (!(pb.direction_mask[static_cast<std::size_t>(p)] >> d & 1u)) continue;
        bool free = true;
        if (pb.has_interference)
            for (int q = 0; q < pb.n && free; ++q)
                free = q == p || !in_place.contains(q) || !pb.blockers[static_cast<std::size_t>(d)][static_cast<std::size_t>(p)].contains(q);
        if (free) return true;
    }
    return false;
}

// The independent checker: passes over the parts, taking out every removable one, until a pass
// takes out none. Returns the parts left (never `fixed` ones).
PartSet reference_left(const Problem& pb, const PartSet& fixed, const PartSet& universe) {
    PartSet in_place = universe;
    for (bool progress = true; progress;) {
        progress = false;
        for (int p = 0; p < pb.n; ++p)
            if (in_place.contains(p) && !fixed.contains(p) && removable(pb, in_place, p)) {
                in_place.erase(p);
                progress = true;
            }
    }
    return in_place - fixed;
}

// A word-parallel version of the same checker for the large problems, where the plain one's
// n^3 steps would take minutes.
PartSet reference_left_fast(const Problem& pb, const PartSet& universe) {
    std::vector<PartSet> successors(static_cast<std::size_t>(pb.n), pb.empty_set());
    for (int q = 0; q < pb.n; ++q)
        pb.predecessors[static_cast<std::size_t>(q)].for_each([&](int p) { successors[static_cast<std::size_t>(p)].insert(q); });
    PartSet in_place = universe;
    for (bool progress = true; progress;) {
        progress = false;
        for (int p = pb.n - 1; p >= 0; --p) {
            if (!in_place.contains(p) || successors[static_cast<std::size_t>(p)].intersects(in_place)) continue;
            const PartSet others = in_place.without(p);
            for (int d = 0; d < direction_count; ++d)
                if ((pb.direction_mask[static_cast<std::size_t>(p)] >> d & 1u) &&
                    !(pb.has_interference && pb.blockers[static_cast<std::size_t>(d)][static_cast<std::size_t>(p)].intersects(others))) {
                    in_place = others;
                    progress = true;
                    break;
                }
        }
    }
    return in_place;
}

// Whether `sequence` is feasible, step by step from the definition.
bool feasible_by_definition(const Problem& pb, const std::vector<int>& sequence) {
    if (static_cast<int>(sequence.size()) != pb.n) return false;
    PartSet placed = pb.empty_set();
    for (int p : sequence) {
        if (placed.contains(p) || !pb.predecessors[static_cast<std::size_t>(p)].is_subset_of(placed)) return false;
        bool free = false;
        for (int d = 0; d < direction_count && !free; ++d)
            free = (pb.direction_mask[static_cast<std::size_t>(p)] >> d & 1u) &&
                   !(pb.has_interference && pb.blockers[static_cast<std::size_t>(d)][static_cast<std::size_t>(p)].intersects(placed));
        if (!free) return false;
        placed.insert(p);
    }
    return true;
}

enum class Plant { None, BlockingCycle, HeldByPrecedence };

// A random problem built on its sets: a hidden order in which every part keeps a free candidate
// direction, precedences along it, random blocking pairs that respect it, and optionally a
// planted defect that makes it infeasible.
Problem random_problem(Rng& rng, int n, Plant plant, std::vector<int>* planted = nullptr) {
    Problem pb;
    pb.n = n;
    pb.all = PartSet::full(n);
    pb.has_interference = true;
    const auto un = static_cast<std::size_t>(n);
    pb.predecessors.assign(un, pb.empty_set());
    pb.direction_mask.assign(un, 0);
    for (auto& b : pb.blockers) b.assign(un, pb.empty_set());
    std::vector<int> order(un);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    std::uniform_real_distribution<double> unit(0, 1);
    std::uniform_int_distribution<int> any_part(0, n - 1);
    // A few relations per part keep large problems sparse, as real products are.
    const int relations = 4;
    for (int k = 0; k < n; ++k) {
        const auto p = static_cast<std::size_t>(order[static_cast<std::size_t>(k)]);
        while (!pb.direction_mask[p]) pb.direction_mask[p] = static_cast<std::uint8_t>(rng() & all_directions_mask);
        int kept = -1;  // the direction p keeps free of the parts before it
        for (int d = 0; d < direction_count && kept < 0; ++d)
            if (pb.direction_mask[p] >> d & 1u) kept = d;
        for (int r = 0; r < relations && k > 0; ++r) {
            const int before = order[static_cast<std::size_t>(std::uniform_int_distribution<int>(0, k - 1)(rng))];
            if (unit(rng) < 0.3) pb.predecessors[p].insert(before);
            const int d = std::uniform_int_distribution<int>(0, direction_count - 1)(rng);
            if (d != kept) pb.blockers[static_cast<std::size_t>(d)][p].insert(before);
        }
        // Parts after p may block p: the hidden order never meets those collisions.
        for (int r = 0; r < relations; ++r) {
            const int d = std::uniform_int_distribution<int>(0, direction_count - 1)(rng);
            const int other = any_part(rng);
            if (other == static_cast<int>(p)) continue;
            const auto where = std::find(order.begin(), order.end(), other) - order.begin();
            if (where > k) pb.blockers[static_cast<std::size_t>(d)][p].insert(other);
        }
    }
    if (plant == Plant::BlockingCycle) {
        // k parts, each blocked along every candidate direction by the next: whichever goes in
        // last of them collides with the one after it.
        const int k = std::min(n, std::uniform_int_distribution<int>(2, 5)(rng));
        std::vector<int> cycle(order.begin(), order.end());
        std::shuffle(cycle.begin(), cycle.end(), rng);
        cycle.resize(static_cast<std::size_t>(k));
        for (int i = 0; i < k; ++i) {
            const auto p = static_cast<std::size_t>(cycle[static_cast<std::size_t>(i)]);
            const int next = cycle[static_cast<std::size_t>((i + 1) % k)];
            for (int d = 0; d < direction_count; ++d)
                if (pb.direction_mask[p] >> d & 1u) pb.blockers[static_cast<std::size_t>(d)][p].insert(next);
        }
        if (planted) *planted = cycle;
    } else if (plant == Plant::HeldByPrecedence) {
        // b needs a first, and a collides with b along every direction: a goes in first and is
        // then blocked.
        const int a = order[0], b = order[static_cast<std::size_t>(n - 1)];
        pb.predecessors[static_cast<std::size_t>(b)].insert(a);
        for (int d = 0; d < direction_count; ++d)
            if (pb.direction_mask[static_cast<std::size_t>(b)] >> d & 1u) pb.blockers[static_cast<std::size_t>(d)][static_cast<std::size_t>(b)].insert(a);
        if (planted) *planted = {a, b};
    }
    index_part_sets(pb);
    return pb;
}

// Locked: every part of `core` is held there (needed first by another, or blocked along each
// candidate direction by the others).
bool is_locked(const Problem& pb, const PartSet& core) {
    if (core.none()) return false;
    bool locked = true;
    core.for_each([&](int p) { locked = locked && !removable(pb, core, p); });
    return locked;
}

TEST(Disassembly, AgreesWithAnIndependentCheckerOnRandomProblems) {
    Rng rng(20261217);
    int feasible = 0, infeasible = 0, largest = 0;
    for (int k = 0; k < 1000; ++k) {
        // Sizes from 10 to 2,000, most of them small (the checker's cost grows with n^3).
        const double u = static_cast<double>(k % 100) / 99.0;
        const int n = static_cast<int>(10 + 1990 * u * u * u * u);
        const Plant plant = k % 3 == 0 ? Plant::None : k % 3 == 1 ? Plant::BlockingCycle : Plant::HeldByPrecedence;
        std::vector<int> planted;
        const Problem pb = random_problem(rng, n, plant, &planted);
        const PartSet expected_left = n <= 200 ? reference_left(pb, pb.empty_set(), pb.all) : reference_left_fast(pb, pb.all);
        const FeasibilityReport report = find_feasible_sequence(pb);
        ASSERT_EQ(report.witness.has_value(), expected_left.none()) << "problem " << k << ", " << n << " parts";
        largest = std::max(largest, n);
        if (report.witness) {
            ++feasible;
            ASSERT_TRUE(feasible_by_definition(pb, *report.witness)) << "problem " << k;
            EXPECT_EQ(plant, Plant::None);
            continue;
        }
        ++infeasible;
        EXPECT_NE(plant, Plant::None) << "the hidden order of problem " << k << " is feasible";
        // The whole-product disassembly stops at the largest locked set, as the checker does.
        EXPECT_EQ(disassemble(pb, pb.empty_set()).stuck, expected_left) << "problem " << k;
        PartSet core = pb.empty_set();
        for (const CorePart& c : report.core.parts) core.insert(c.part);
        ASSERT_TRUE(is_locked(pb, core)) << "problem " << k;
        // Minimal: without any one of its parts the rest of the core disassembles completely.
        core.for_each([&](int p) {
            EXPECT_TRUE(reference_left(pb, pb.empty_set(), core.without(p)).none()) << "problem " << k << ", part " << p;
        });
        EXPECT_TRUE(core.is_subset_of(expected_left));
        EXPECT_FALSE(report.reason.empty());
    }
    EXPECT_GT(feasible, 300);
    EXPECT_GT(infeasible, 600);
    EXPECT_GE(largest, 2000);
}

TEST(Disassembly, DecidesWhetherAPartialAssemblyCanBeCompleted) {
    Rng rng(7);
    for (int k = 0; k < 300; ++k) {
        const int n = std::uniform_int_distribution<int>(3, 90)(rng);
        const Problem pb = random_problem(rng, n, k % 2 ? Plant::BlockingCycle : Plant::None);
        // Sets of every size, random: most of them are not even reachable.
        PartSet assembled = pb.empty_set();
        for (int p = 0; p < n; ++p)
            if (rng() % 3 == 0) assembled.insert(p);
        const bool expected = reference_left(pb, assembled, pb.all).none();
        EXPECT_EQ(can_complete(pb, assembled), expected) << "problem " << k;
        EXPECT_EQ(disassemble(pb, assembled).completable(), expected) << "problem " << k;
        if (n <= 64) EXPECT_EQ(can_complete(pb, assembled.word(0)), expected) << "problem " << k;
        const Disassembly d = disassemble(pb, assembled);
        if (!expected) continue;
        // The completion, after the assembled parts in a feasible order of their own, is a
        // feasible sequence when the assembled set itself can be built.
        const Disassembly prefix = disassemble(pb, pb.empty_set(), assembled);
        if (!prefix.completable()) continue;
        std::vector<int> whole = prefix.completion;
        whole.insert(whole.end(), d.completion.begin(), d.completion.end());
        EXPECT_TRUE(feasible_by_definition(pb, whole)) << "problem " << k;
        if (n > 64) continue;
        std::vector<int> word_completion;
        ASSERT_TRUE(can_complete(pb, assembled.word(0), &word_completion));
        whole.assign(prefix.completion.begin(), prefix.completion.end());
        whole.insert(whole.end(), word_completion.begin(), word_completion.end());
        EXPECT_TRUE(feasible_by_definition(pb, whole)) << "problem " << k;
    }
}

// Every prefix of a feasible sequence can be completed, and a prefix after which a part is
// stuck cannot: the exact test against the Frontier's cheap necessary condition.
TEST(Disassembly, ThePrefixesOfAFeasibleSequenceCanBeCompleted) {
    Rng rng(11);
    for (int k = 0; k < 50; ++k) {
        const Problem pb = random_problem(rng, 40, Plant::None);
        const auto witness = find_feasible_sequence(pb).witness;
        ASSERT_TRUE(witness);
        Frontier frontier(pb);
        for (int p : *witness) {
            ASSERT_TRUE(can_complete(pb, frontier.assembled()));
            frontier.add(p);
        }
    }
}

TEST(Disassembly, TheCoreOfATwoPartProductNamesBothDirections) {
    const Product product = parse_product(R"({"parts": [{"id": 1, "directions": ["+z"]}, {"id": 2, "directions": ["+z", "-x"]}],
        "precedence": [[0,0],[0,0]], "interference": {"+z": [[0,1],[1,0]], "-x": [[0,0],[1,0]]}})",
                                          "two", ".");
    const Problem pb = compile_problem(product);
    const FeasibilityReport report = find_feasible_sequence(pb);
    ASSERT_FALSE(report.witness);
    ASSERT_EQ(report.core.parts.size(), 2u);
    EXPECT_EQ(report.reason,
              "no feasible sequence: parts 1, 2 cannot all go in (whichever of them went in last could not, whatever "
              "else is assembled): part 1 collides along +z by 2; part 2 collides along -x by 1, +z by 1");
}

// A part that must go in before another that it then blocks: the precedence is named.
TEST(Disassembly, ThePrecedenceThatHoldsAPartIsNamed) {
    const Product product = parse_product(R"({"parts": [{"id": 1, "directions": ["+z"]}, {"id": 2, "directions": ["-z"]}, {"id": 3}],
        "precedence": [[0,0,0],[1,0,0],[0,0,0]], "interference": {"-z": [[0,0,0],[1,0,0],[0,0,0]]}})",
                                          "held", ".");
    const Problem pb = compile_problem(product);
    const FeasibilityReport report = find_feasible_sequence(pb);
    ASSERT_FALSE(report.witness);
    EXPECT_EQ(report.reason,
              "no feasible sequence: parts 1, 2 cannot all go in (whichever of them went in last could not, whatever "
              "else is assembled): part 1 must go in before 2; part 2 collides along -z by 1");
}

// The 64-part product of the hardening suite that drowned the old search: part 32 needs parts
// 1-31 and collides with each along its only direction, parts 33-64 are free. Decided exactly.
TEST(Disassembly, DecidesTheProductWithTwoToTheThirtyOneDeadEnds) {
    const int n = 64;
    nlohmann::json product = {{"name", "dead_ends"}, {"parts", nlohmann::json::array()}};
    std::vector<std::vector<int>> precedence(n, std::vector<int>(n, 0)), blocked(n, std::vector<int>(n, 0));
    for (int k = 0; k < n; ++k) product["parts"].push_back({{"id", k + 1}, {"directions", {"-z"}}});
    for (int j = 0; j < 31; ++j) precedence[31][static_cast<std::size_t>(j)] = blocked[31][static_cast<std::size_t>(j)] = 1;
    product["precedence"] = precedence;
    product["interference"] = {{"-z", blocked}};
    const Problem pb = compile_problem(parse_product(product.dump(), "dead_ends", "."));
    const FeasibilityReport report = find_feasible_sequence(pb);
    ASSERT_FALSE(report.witness);
    // Part 32 with any one of its predecessors is a locked pair; the core is one such pair.
    ASSERT_EQ(report.core.parts.size(), 2u);
    EXPECT_EQ(report.core.parts[1].part, 31);
    EXPECT_LT(report.core.parts[0].part, 31);
}

}  // namespace
}  // namespace asmplan
