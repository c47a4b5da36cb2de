// SPDX-License-Identifier: Apache-2.0
// Rack slots laid out for the product being planned (issue 29, item 8): a cell with a rack area
// instead of a slot per part, asmplan's generic cell among them, gives each part without a slot
// of its own one sized to the part.
#pragma once

#include "model/product.hpp"
#include "model/workcell.hpp"

namespace asmplan {

/// The cell with a rack slot for every part the cell names none for, laid out in its rack area:
/// rows along +x from the area's corner, further rows along +y, the largest parts first, each
/// slot a square as wide as the part's largest dimension (attributes length, breadth, height)
/// and the gap; the
/// grasp point over the slot's centre, half that dimension above the table, the tool pointing
/// down. A cell without a rack area is returned as it is. Throws ValidationError naming the cell
/// and the part when a part has no size or the parts do not fit the area.
Workcell with_rack_laid_out(const Workcell& cell, const Product& product);

}  // namespace asmplan
