// SPDX-License-Identifier: Apache-2.0
// Enclosed-shell products: the feasible assembly directions of Song et al. 2014 section 3.2,
// compiled into the interference model every solver already uses.
//
// Every part goes in along the shaft axis Y, from the +Y side or the -Y side of the shell; a
// part of a radial subassembly is moved radially inside the shell first (written ±YRa). With
// a_ij = 1 when part i, moved along +Y, collides with part j (section 3.1), equation 2 for a
// part E and the temporary assembly S_c gives
//   +a_y = sum over p in S_c of a_pE,   -a_y = sum over p in S_c of a_Ep,
// with the terms of parts in E's own subassembly set to 0. For an axial E, S_c is every part
// assembled: E cannot go in when both are positive, goes in as -Y when -a_y > 0 and as +Y
// when +a_y > 0. So -Y is closed by any assembled p with a_pE = 1 and +Y by any with a_Ep = 1,
// and the free set depends on the assembled set only: these are the blockers of Problem.
//
// For a radial E, S_c is the radial parts assembled: -a_y > 0 makes the step infeasible
// (both senses closed); then over the radial parts with a smaller component code, +a_y > -a_y
// gives +YRa, the reverse -YRa, equality ±YRa. The second sum of -a_y is part of the first,
// so it is 0 once the step is feasible, and +YRa is exactly "-Y closed by a smaller-coded
// radial p with a_pE = 1".
//
// Reading of the labels: "-Y" is the side the part enters from. With a_Ep = 1 the part p lies
// on E's +Y side, so E must come from -Y; this reading makes every step of the paper's Table 2
// but one agree with Figure 4 (docs/shell-products.md).
//
// Two precedence rules of section 3.1 are added: the foundation comes first (the assembly
// starts from the shell, "Basic" in Table 2), and a radial part comes before every axial part
// it is related to (a_ij or a_ji = 1, or in contact when the contact matrix is given): the
// paper's "the radial subassembly should be assembled before the axial subassembly which has
// assembly relation with it".
//
// A change between the +Y and -Y sides turns the foundation over; D of equation 5 counts these
// changes, which is the direction-change count of the run rule (objective/metrics.hpp) over
// the two senses of Y.
#pragma once

#include <string>

#include "constraints/problem.hpp"

namespace asmplan {

// Fills the shell fields of `pb` (called by compile_problem for a product with a shell model).
void compile_shell(const Product& product, Problem& pb);

// The paper's notation for a step: "Basic" for the foundation placed first, "+Y"/"-Y" for an
// axial part, "+YRa"/"-YRa" for a radial one; `directions` may hold both senses ("±Y", "±YRa").
std::string shell_direction_notation(const Problem& pb, int part_index, std::uint8_t directions, bool first_step);

std::string_view to_string(ShellRole role);

// Why `part_index` cannot go in after `assembled`: "+Y closed by 17; -Y closed by 1, 3, 15",
// or the missing predecessors.
std::string explain_blocked(const Problem& pb, int part_index, const PartSet& assembled);

}  // namespace asmplan
