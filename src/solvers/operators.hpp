// SPDX-License-Identifier: Apache-2.0
// Operators shared by several algorithms: constructions, repairs, moves and crossover.
// Sequences hold 0-based part indices.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "objective/objective.hpp"
#include "solvers/run_tracker.hpp"

namespace asmplan::ops {

/// Whether a metaheuristic works in the feasible space (constructions and repairs) or on raw
/// permutations as its paper does; declared by every solver that offers the choice.
extern const ParamSpec feasible_space;

std::vector<int> identity(int n);
std::vector<int> random_permutation(int n, Rng& rng);

/// Up to this many parts every construction step is guarded (CompletionGuard): a refused part
/// costs a disassembly of one-word sets, and no construction meets a dead end. Beyond it a guard
/// costs a millisecond per refused part on thousands of parts, more than a run's time limit
/// allows per construction: constructions run unguarded with a cheap look-ahead, up to
/// `attempts` times, and one that still meets a dead end ends as it did before (the witness,
/// or an infeasible sequence from the repair).
inline constexpr int exact_guard_parts = 64;

/// Runs `build(exact)` as that rule says and returns the last attempt. `build` returns a feasible
/// sequence, or at a dead end a shorter one (the repair, run with one attempt, returns the rest
/// in its order instead), so the length alone says whether an attempt got through.
std::vector<int> construct(const Problem& pb, int attempts, const std::function<std::vector<int>(bool exact)>& build);

/// A random feasible sequence: each step picks uniformly among the parts that can be added and
/// leave a completion (CompletionGuard, constraints/disassembly.hpp), so no construction meets a
/// dead end.
std::vector<int> random_feasible(const Problem& pb, Rng& rng);
/// One attempt: guarded at every step when `exact`; shorter than n at a dead end (unguarded, or
/// an infeasible product).
std::vector<int> random_feasible(const Problem& pb, Rng& rng, bool exact);

/// GRASP-style construction: with probability `greediness` the next part is drawn among the
/// feasible parts of least step cost (LinearWeights), otherwise among all feasible parts; in
/// both cases only among those that leave a completion.
std::vector<int> greedy_feasible(const Problem& pb, const LinearWeights& w, Rng& rng, double greediness);
std::vector<int> greedy_feasible(const Problem& pb, const LinearWeights& w, Rng& rng, double greediness, bool exact);

/// Mishra and Deb 2017 section 2.2, new eggs: with probability p the next part is the one (not yet placed)
/// with the fewest precedences, otherwise a random part not yet placed. With
/// `feasible_only`, both draws are limited to the parts that can be added now and leave a
/// completion.
std::vector<int> least_precedences(const Problem& pb, Rng& rng, double p, bool feasible_only);
std::vector<int> least_precedences(const Problem& pb, Rng& rng, double p, bool feasible_only, bool exact);

/// Turns a vector of part indices with repeats or gaps into a permutation: the first occurrence
/// of each part stays, repeated positions take the missing parts in increasing order
/// (the repair of Mishra and Deb 2017 Figure 3 as described in its text).
///   3 1 3 0 1  ->  3 1 2 0 4
void repair_permutation(std::vector<int>& seq, int n);

/// Moves a permutation into the feasible space while keeping its order where it can: at each
/// step the earliest part of `seq` that can be added and leaves a completion is placed next (a
/// stable topological order that never enters a dead end), so the result is feasible whenever
/// the product is.
///   with 4 before 2 required:  2 4 1 3  ->  4 2 1 3
void repair_precedence(const Problem& pb, std::vector<int>& seq);
/// One attempt: guarded at every step when `exact`, else a dead end leaves the rest in its order.
void repair_precedence(const Problem& pb, std::vector<int>& seq, bool exact);

/// swap: 1 2 3 4 5 (i=1, j=3) -> 1 4 3 2 5
void swap_move(std::vector<int>& seq, int i, int j);
/// insert: take the element at i and put it at j:  1 2 3 4 5 (i=1, j=3) -> 1 3 4 2 5
void insert_move(std::vector<int>& seq, int i, int j);
/// shift sub-sequence [a, b] to start at position `to` (Shan et al. 2006 mechanism 1):
///   1 2 3 (4 5 6 7) 8 9 -> 1 (4 5 6 7) 2 3 8 9
void shift_subsequence(std::vector<int>& seq, int a, int b, int to);
/// reverse sub-sequence [a, b] in place (Shan et al. 2006 mechanism 2):
///   1 2 3 (4 5 6 7) 8 9 -> 1 2 3 (7 6 5 4) 8 9
void reverse_subsequence(std::vector<int>& seq, int a, int b);

/// The directions each part of a feasible `seq` can go in along at its step (0 where it cannot).
std::vector<std::uint8_t> step_free_directions(const Problem& pb, const std::vector<int>& seq);

/// Every `to` for which shift_subsequence(seq, a, b, to) leaves the feasible `seq` feasible (to != a),
/// from `free` = step_free_directions(pb, seq), in O(n (b - a + 1)) rather than a check per position.
void block_move_targets(const Problem& pb, const std::vector<int>& seq, const std::vector<std::uint8_t>& free, int a,
                        int b, std::vector<int>& targets);

/// The note an ant colony adds to its result when ants met dead ends and took the fallback.
std::string ants_at_dead_ends(std::uint64_t dead_ends, std::uint64_t ants);

/// One random neighbour in the feasible space: a random part moved to a random other position
/// where the sequence stays feasible (from an infeasible sequence: an insert move and repair).
/// Never returns the same feasible sequence unless no part can move at all.
void random_feasible_move(const Problem& pb, std::vector<int>& seq, Rng& rng);

/// The initial population of the population-based solvers: `size` random feasible sequences
/// (feasible_space) or random permutations (the papers' configurations), each evaluated.
/// Stops early when the tracker says stop.
void initial_population(const Problem& pb, RunTracker& tracker, Rng& rng, int size, bool feasible_space,
                        std::vector<std::vector<int>>& population, std::vector<double>& costs);

/// Cut-and-crossfill (pyevolve G1DListCrossoverCutCrossfill, used by Lakshman and Yatindra 2017): the child keeps
/// mom[0..cut) and fills the rest with dad's parts in dad's order.
///   mom 1 2 3 4 5, dad 5 4 3 2 1, cut 2 -> 1 2 5 4 3
std::vector<int> cut_crossfill(const std::vector<int>& mom, const std::vector<int>& dad, int cut);

/// Swap mutation (pyevolve G1DListMutatorSwap): each position swaps with a random position with
/// probability pmut (or round(pmut*n) random swaps when pmut*n >= 1). Returns the swaps made.
int swap_mutation(std::vector<int>& seq, double pmut, Rng& rng);

/// First-improvement descent over block moves (Or-opt: a block of 1, 2 or 3 consecutive parts
/// moved elsewhere, single parts first) kept in the feasible space; stops at a local optimum or
/// when the tracker says stop. Returns the final cost. Blocks matter: on the 14-component
/// product the IHS sequence of Mishra and Deb 2017 is a local optimum for single-part moves, left only by
/// moving the pair (5 6) or the run (11 12 13 14) at once.
double insertion_descent(const Problem& pb, RunTracker& tracker, std::vector<int>& seq, double cost, Rng& rng);

}  // namespace asmplan::ops
