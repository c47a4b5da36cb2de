// SPDX-License-Identifier: Apache-2.0
// The compiled constraint model every evaluator and solver works on: sets of 0-based part
// indices (constraints/part_set.hpp), built once from a validated Product.
//
// Feasibility of adding part p to the set S already assembled:
//   precedence: every predecessor of p is in S;
//   interference (when matrices are given): some candidate direction d of p has
//   I_d[p][j] = 0 for every j in S (assembly by disassembly, Murali et al. 2018 and Wang et al. 2005).
// With interference the set of free directions depends on S only, never on the order inside S.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <type_traits>
#include <vector>

#include "constraints/part_set.hpp"
#include "model/product.hpp"

namespace asmplan {

// A set of at most 64 parts in one word: the exact DP's state (solvers/exact.cpp).
using PartMask = std::uint64_t;

// The role of a part in an enclosed-shell product (Song et al. 2014 section 2).
enum class ShellRole : std::uint8_t { Foundation, Axial, Radial };

inline PartMask bit_of(int part_index) { return PartMask{1} << part_index; }
inline int popcount(PartMask m) { return std::popcount(m); }

// The set operations the constraint tests need, for both set types, so the tests are written once.
inline bool set_contains(PartMask s, int p) { return (s >> p) & 1u; }
inline bool set_contains(const PartSet& s, int p) { return s.contains(p); }
inline bool sets_intersect(PartMask a, PartMask b) { return (a & b) != 0; }
inline bool sets_intersect(const PartSet& a, const PartSet& b) { return a.intersects(b); }
inline bool set_within(PartMask a, PartMask b) { return (a & ~b) == 0; }
inline bool set_within(const PartSet& a, const PartSet& b) { return a.is_subset_of(b); }
inline void set_insert(PartMask& s, int p) { s |= bit_of(p); }
inline void set_insert(PartSet& s, int p) { s.insert(p); }

// The problem's part sets in one-word form, filled only for products of at most 64 parts.
struct NarrowSets {
    std::vector<PartMask> predecessors;
    std::vector<PartMask> successors;  // the parts that need part i before them
    std::array<std::vector<PartMask>, direction_count> blockers;
    std::vector<PartMask> subassembly_mask;
    PartMask all = 0;
};

// A feasible sequence of a problem, searched for once and shared by the problem's copies: the
// solvers' constructions fall back on it at dead ends (find_witness in constraints/feasibility.hpp).
struct WitnessCache {
    std::once_flag once;
    std::optional<std::vector<int>> witness;
};

struct Problem {
    // The product it was compiled from, owned and immutable: a Problem is a value that stays
    // valid when the Product it came from is changed or gone, and copies share it.
    std::shared_ptr<const Product> product;
    std::shared_ptr<WitnessCache> witness_cache = std::make_shared<WitnessCache>();
    int n = 0;
    std::vector<PartSet> predecessors;           // precedence: parts required before part i
    std::vector<std::uint8_t> direction_mask;    // candidate directions of part i
    std::vector<std::uint64_t> tool_mask;        // candidate tools of part i (bits into tool_names)
    std::vector<std::string> tool_names;
    std::vector<int> operation;                  // operation-type id of part i
    std::vector<std::string> operation_names;
    std::vector<std::vector<int>> stability;     // SM[i][j]
    int max_stability = 0;
    std::vector<std::vector<double>> transition;  // travel cost i -> j; zeros when not given
    bool has_transition = false;
    bool has_interference = false;
    // blockers[d][i]: parts j with I_d[i][j] = 1.
    std::array<std::vector<PartSet>, direction_count> blockers;
    int base = -1;                               // index of the base part, or -1
    std::vector<int> subassembly_of;             // subassembly index of part i, or -1
    std::vector<PartSet> subassembly_mask;
    PartSet all;
    NarrowSets narrow;  // the same sets as words when n <= 64
    // The same relations as lists, for incremental updates (constraints/frontier.hpp):
    // successors[p]: parts that have p among their predecessors;
    // obstructs[q]: (i, directions) where part i, moved along any of those directions, hits q.
    std::vector<std::vector<int>> successors;
    std::vector<int> predecessor_count;
    std::vector<std::vector<std::pair<int, std::uint8_t>>> obstructs;
    // The subassemblies in effect: the product's, or for a shell product without any, the ones
    // identified from its contacts and interference (constraints/subassembly_identification).
    std::vector<Subassembly> subassemblies;
    bool subassemblies_identified = false;
    // Enclosed-shell products only (constraints/shell.hpp); empty otherwise.
    std::vector<ShellRole> shell_role;
    RelationMatrix relation;  // as given, or built from the model

    bool is_shell() const { return !shell_role.empty(); }

    PartSet empty_set() const { return PartSet(n); }

    // The directions along which part i, moved, hits part j (I_d[i][j] = 1).
    std::uint8_t collision_directions(int i, int j) const {
        if (!has_interference) return 0;
        std::uint8_t dirs = 0;
        for (std::size_t d = 0; d < blockers.size(); ++d)
            if (blockers[d][static_cast<std::size_t>(i)].contains(j)) dirs = static_cast<std::uint8_t>(dirs | 1u << d);
        return dirs;
    }

    // Directions of part i free of collision with the parts in `assembled`.
    template <class Set>
    std::uint8_t free_directions(int i, const Set& assembled) const {
        std::uint8_t mask = direction_mask[static_cast<std::size_t>(i)];
        if (!has_interference) return mask;
        for (int d = 0; d < direction_count; ++d)
            if ((mask >> d & 1u) && sets_intersect(blockers_of<Set>(d)[static_cast<std::size_t>(i)], assembled))
                mask = static_cast<std::uint8_t>(mask & ~(1u << d));
        return mask;
    }
    template <class Set>
    bool precedence_ok(int i, const Set& assembled) const {
        return set_within(predecessors_of<Set>()[static_cast<std::size_t>(i)], assembled);
    }
    // The directions p may be added along, or 0 when p cannot be added to `assembled` now.
    template <class Set>
    std::uint8_t insertion_directions(int i, const Set& assembled) const {
        return precedence_ok(i, assembled) ? free_directions(i, assembled) : std::uint8_t{0};
    }
    // 1 when moving from `last` to `next` leaves last's subassembly unfinished (Song et al. 2014's G).
    // `assembled_with_last` holds the parts before `next`, `last` among them.
    template <class Set>
    int separation(int last, int next, const Set& assembled_with_last) const {
        const int s = subassembly_of[static_cast<std::size_t>(last)];
        if (s < 0) return 0;
        const Set& members = subassemblies_of<Set>()[static_cast<std::size_t>(s)];
        if (set_within(members, assembled_with_last)) return 0;
        return set_contains(members, next) ? 0 : 1;
    }

    template <class Set>
    const std::vector<Set>& predecessors_of() const {
        if constexpr (std::is_same_v<Set, PartMask>) return narrow.predecessors;
        else return predecessors;
    }
    template <class Set>
    const std::vector<Set>& blockers_of(int d) const {
        if constexpr (std::is_same_v<Set, PartMask>) return narrow.blockers[static_cast<std::size_t>(d)];
        else return blockers[static_cast<std::size_t>(d)];
    }
    template <class Set>
    const std::vector<Set>& subassemblies_of() const {
        if constexpr (std::is_same_v<Set, PartMask>) return narrow.subassembly_mask;
        else return subassembly_mask;
    }
};

Problem compile_problem(const Product& product);

// The parts in an order where each comes after its predecessors (Kahn's algorithm; precedence is
// acyclic, validated), and for each part every part that must come before it (the transitive
// closure of the precedence).
std::vector<int> topological_order(const Problem& pb);
std::vector<PartSet> ancestor_sets(const Problem& pb);

// Refreshes pb.narrow, pb.successors and pb.obstructs from the part sets; whoever changes the
// sets of a compiled problem calls it.
void index_part_sets(Problem& pb);

// Part ids (1..n, as files and users give them) from and to the problem's 0-based indices.
// sequence_from_ids throws UsageError when `ids` is not a permutation of 1..n.
std::vector<int> sequence_from_ids(const Problem& problem, const std::vector<int>& ids);
std::vector<int> ids_from_sequence(const std::vector<int>& sequence);

}  // namespace asmplan
