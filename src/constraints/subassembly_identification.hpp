// SPDX-License-Identifier: Apache-2.0
// Subassembly identification for enclosed-shell products, Song et al. 2014 section 2.
//
// The paper's steps: choose the foundation part b; take the contact (adjacency) matrix C and
// the interference matrix A; split the other parts into the axial candidates S_ap and the
// radial candidates S_rp; find the axial subassemblies "with the usual method" (its ref. [6],
// Yang et al. 1999, not reproduced in the paper), then the radial ones without b. The paper
// gives no formula for either split or grouping; asmplan uses these rules, which only read C
// and A (a_ij = 1: part i, moved along +Y, collides with part j):
//   1. b: the shell model's foundation; else the part marked base; else the part in contact
//      with the most parts (then: interfering with the most; then the lowest id).
//   2. S_rp: a part is radial when the parts around it lock it along the axis from both sides
//      (some q with a_pq = 1 and some q with a_qp = 1), starting from q = b and growing to a
//      fixed point over b and the radial parts found so far: such a part cannot travel along
//      the axis inside the shell, so it must have come in radially. S_ap is the rest.
//   3. Axial subassemblies: parts of S_ap that are related (in contact, or interfering either
//      way when C is not given) and interlocked along the axis (a_pq = a_qp = 1, as a seal in a
//      cover's groove): they can only travel together. Connected groups, singletons included.
//   4. Radial subassemblies: the connected groups of S_rp under "related" (b left out).
// Groups are named S_a1, S_a2, ... and S_r1, ... in order of their smallest part id.
#pragma once

#include <string>
#include <vector>

#include "model/product.hpp"

namespace asmplan {

struct SubassemblyIdentification {
    int foundation = 0;  // 1-based
    std::vector<Subassembly> subassemblies;  // axial first, then radial
    std::string foundation_rule;             // which rule of step 1 chose it
};

// The product must have a shell model. Part ids are 1-based.
SubassemblyIdentification identify_subassemblies(const Product& product);

// Step 1 alone (1-based id).
int choose_foundation(const Product& product, std::string* rule = nullptr);

// The identified groups against the product's own list, compared as sets of (kind, parts):
// the names carry no meaning beyond their order.
struct SubassemblyDifference {
    std::vector<Subassembly> only_identified;
    std::vector<Subassembly> only_given;
    bool same() const { return only_identified.empty() && only_given.empty(); }
};
SubassemblyDifference compare_subassemblies(const std::vector<Subassembly>& given, const std::vector<Subassembly>& identified);

// The product with the identified subassemblies and foundation in place of its own, its
// provenance saying so.
Product with_identified_subassemblies(const Product& product, const SubassemblyIdentification& found);

}  // namespace asmplan
