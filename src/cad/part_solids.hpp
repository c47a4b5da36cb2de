// SPDX-License-Identifier: Apache-2.0
// What of a part's shape is the part: its solids. Real CAD files carry more beside them
// (datum planes and axes, sketches, cosmetic thread surfaces, construction surfaces, solids of
// no volume), and some write a part as a closed shell or as loose faces rather than a solid.
// Those that close a volume become solids; the rest is reference geometry, skipped and counted.
#pragma once

#include <TopoDS_Shape.hxx>

#include "cad/cad_model.hpp"

namespace asmplan {

struct PartSolids {
    TopoDS_Shape solids;      // a compound of the part's solids (null when there is none)
    int count = 0;            // the solids in it
    SkippedGeometry skipped;  // what was left out, and what was sewn
};

// The solids of `shape`: its own solids of positive volume, its closed shells made solids, and
// its free faces sewn (within `sewing_tolerance`, mm) where they close a volume. Faces that
// close none, free curves and points, and solids of no volume are counted in `skipped`.
PartSolids part_solids(const TopoDS_Shape& shape, double sewing_tolerance);

}  // namespace asmplan
