// SPDX-License-Identifier: Apache-2.0
// PartSet against std::set, and the frontier and the block-move scan against the direct tests
// of Problem they replace.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "constraints/frontier.hpp"
#include "solvers/operators.hpp"
#include "../support/random_product.hpp"

namespace asmplan {
namespace {

PartSet from(const std::set<int>& members, int n) {
    PartSet s(n);
    for (int p : members) s.insert(p);
    return s;
}

TEST(PartSet, AgreesWithAnOrderedSetAtEveryWidth) {
    std::mt19937_64 rng(7);
    for (int n : {1, 2, 63, 64, 65, 127, 128, 129, 300, 2000}) {
        std::uniform_int_distribution<int> part(0, n - 1);
        for (int trial = 0; trial < 50; ++trial) {
            std::set<int> a, b;
            for (int k = 0; k < n / 3 + 1; ++k) a.insert(part(rng));
            for (int k = 0; k < n / 4 + 1; ++k) b.insert(part(rng));
            const PartSet sa = from(a, n), sb = from(b, n);
            EXPECT_EQ(sa.count(), static_cast<int>(a.size()));
            std::set<int> both, either = a, only_a;
            for (int p : a) (b.count(p) ? both : only_a).insert(p);
            either.insert(b.begin(), b.end());
            EXPECT_EQ(sa & sb, from(both, n));
            EXPECT_EQ(sa | sb, from(either, n));
            EXPECT_EQ(sa - sb, from(only_a, n));
            EXPECT_EQ(sa.intersects(sb), !both.empty());
            EXPECT_EQ(sa.is_subset_of(sb), only_a.empty());
            EXPECT_EQ(sa.count_outside(sb), static_cast<int>(only_a.size()));
            std::vector<int> listed;
            sa.for_each([&](int p) { listed.push_back(p); });
            EXPECT_EQ(listed, std::vector<int>(a.begin(), a.end()));
            // Copies and moves keep the members; a moved-from set stays usable.
            PartSet copy = sa;
            PartSet moved = std::move(copy);
            EXPECT_EQ(moved, sa);
            copy = sb;
            EXPECT_EQ(copy, sb);
            EXPECT_EQ(std::hash<PartSet>{}(moved), std::hash<PartSet>{}(sa));
        }
    }
}

TEST(Frontier, AgreesWithTheDirectTestsOfTheProblem) {
    for (int n : {8, 70, 150}) {
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            testing::RandomProductOptions o;
            o.parts = n;
            o.interference = true;
            o.interference_density = 3.0 / n;
            o.precedence_density = 2.0 / n;
            const Problem pb = compile_problem(testing::random_product(seed, o));
            std::mt19937_64 rng(seed);
            std::vector<int> order = ops::random_permutation(n, rng);
            Frontier frontier(pb);
            PartSet assembled = pb.empty_set();
            for (int p : order) {
                for (int q = 0; q < n; ++q) {
                    if (assembled.contains(q)) continue;
                    ASSERT_EQ(frontier.insertion_directions(q), pb.insertion_directions(q, assembled)) << n << " " << q;
                    ASSERT_EQ(frontier.missing_predecessors(q), pb.predecessors[static_cast<std::size_t>(q)].count_outside(assembled));
                    // leaves_all_free against the definition.
                    PartSet after = assembled.with(q);
                    bool all_free = true;
                    for (int r = 0; r < n; ++r)
                        if (!after.contains(r) && !pb.free_directions(r, after)) all_free = false;
                    ASSERT_EQ(frontier.leaves_all_free(q), all_free) << n << " " << q;
                }
                frontier.add(p);
                assembled.insert(p);
                ASSERT_EQ(frontier.assembled(), assembled);
            }
        }
    }
}

TEST(BlockMoves, TheScanFindsExactlyTheFeasibleTargets) {
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        testing::RandomProductOptions o;
        o.parts = 12;
        o.interference = true;
        o.keep_feasible = true;
        o.interference_density = 0.1;
        o.precedence_density = 0.15;
        const Problem pb = compile_problem(testing::random_product(seed, o));
        std::mt19937_64 rng(seed);
        const std::vector<int> seq = ops::random_feasible(pb, rng);
        ASSERT_TRUE(is_feasible(pb, seq)) << seed;
        const auto free = ops::step_free_directions(pb, seq);
        std::vector<int> targets;
        for (int a = 0; a < pb.n; ++a)
            for (int b = a; b < std::min(pb.n, a + 3); ++b) {
                ops::block_move_targets(pb, seq, free, a, b, targets);
                std::set<int> found(targets.begin(), targets.end());
                EXPECT_EQ(found.size(), targets.size()) << "a target listed twice";
                for (int to = 0; to <= pb.n - (b - a + 1); ++to) {
                    if (to == a) continue;
                    std::vector<int> trial = seq;
                    ops::shift_subsequence(trial, a, b, to);
                    EXPECT_EQ(found.count(to) == 1, is_feasible(pb, trial))
                        << "seed " << seed << " block [" << a << ", " << b << "] to " << to;
                }
            }
    }
}

}  // namespace
}  // namespace asmplan
