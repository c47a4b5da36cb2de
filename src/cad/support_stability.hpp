// SPDX-License-Identifier: Apache-2.0
// The stability matrix of a CAD product from its contacts and gravity (issue 29, item 4).
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "model/direction.hpp"
#include "model/product.hpp"

namespace asmplan {

// stability[i][j] for part j put in right after part i, on the 0/1/2 scale of Mishra and Deb
// 2017 (docs/product-format.md): 2 when i holds j up against gravity (-z of the product's frame)
// or fastens it (`fastened` pairs {holder, held}: a nut after its shaft, a screw after the part it
// is in); 1 when they touch otherwise (j then leans on i, or is held by friction alone); 0 when
// they do not touch. removal is the sweep's (cad/sweep_interference.hpp): j rests on i when they
// touch and j, moved along -z, runs into i. Without a -z sweep no part is known to rest on
// another, and touching is 1.
IntMatrix support_stability(const std::map<Direction, IntMatrix>& removal, const IntMatrix& contact,
                            const std::vector<std::pair<int, int>>& fastened);

}  // namespace asmplan
