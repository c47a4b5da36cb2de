// SPDX-License-Identifier: Apache-2.0
// Shelf packing, first fit decreasing height (Coffman et al. 1980, FFDH): the slots from the
// largest down, each in the first row that has room for it, else in a new row as deep as it. A
// square per part, whatever way up it is presented: the layout needs the largest dimension
// only, which every imported part has, and no slot overlaps another however the part lies.
#include "taskplan/rack_layout.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "util/errors.hpp"

namespace asmplan {

Workcell with_rack_laid_out(const Workcell& cell, const Product& product) {
    if (!cell.rack_area) return cell;
    Workcell out = cell;
    const RackArea& area = *cell.rack_area;
    struct Slot {
        const Part* part;
        double size;
    };
    std::vector<Slot> slots;
    for (const Part& part : product.parts) {
        if (cell.rack.count(part.id)) continue;
        const PartAttributes& a = part.attributes;
        const double size = std::max({a.length.value_or(0), a.breadth.value_or(0), a.height.value_or(0)});
        if (!(size > 0))
            throw ValidationError(
                fmt::format("{}: rack_area: part {} ('{}') has no size (attributes length, breadth, height) "
                            "to lay out its slot by; give it a slot in rack",
                            cell.source, part.id, part.name));
        slots.push_back({&part, size});
    }
    // Largest first; equal sizes in part order, so the layout is the same on every run.
    std::stable_sort(slots.begin(), slots.end(), [](const Slot& a, const Slot& b) { return a.size > b.size; });
    struct Row {
        double y, depth, used;
    };
    std::vector<Row> rows;
    double rows_depth = 0;
    for (const Slot& s : slots) {
        const double side = s.size + area.gap_mm;
        auto row = std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.used + side <= area.width_mm; });
        if (row == rows.end()) {
            if (side > area.width_mm || rows_depth + side > area.depth_mm)
                throw ValidationError(fmt::format(
                    "{}: rack_area: the parts do not fit its {:g} x {:g} mm: part {} ('{}', {:g} mm) finds no room beside "
                    "the {} larger or equal; give a larger area or slots in rack",
                    cell.source, area.width_mm, area.depth_mm, s.part->id, s.part->name, s.size,
                    out.rack.size() - cell.rack.size()));
            rows.push_back({rows_depth, side, 0});
            rows_depth += side;
            row = rows.end() - 1;
        }
        out.rack[s.part->id] = {
            area.corner[0] + row->used + side / 2, area.corner[1] + row->y + side / 2, area.corner[2] + s.size / 2, 180, 0, 0};
        row->used += side;
    }
    return out;
}

}  // namespace asmplan
