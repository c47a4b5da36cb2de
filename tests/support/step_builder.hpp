// SPDX-License-Identifier: Apache-2.0
// Writes small STEP assemblies from OpenCASCADE primitives for the CAD import tests: parts
// with known answers (a peg in a blind hole, a stack held by a bolt), built in the test so the
// expected interference follows from the dimensions written here.
#pragma once

#include <string>
#include <vector>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <gp_Pln.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Ax2.hxx>

#include "cad/step_writer.hpp"
#include "util/errors.hpp"

namespace asmplan::testing {

using asmplan::StepPart;

inline TopoDS_Shape box(double x0, double y0, double z0, double x1, double y1, double z1) {
    return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
}

// A cylinder of radius r along z from z0 to z1, centred on (x, y).
inline TopoDS_Shape cylinder_z(double x, double y, double z0, double z1, double r) {
    return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, z0), gp_Dir(0, 0, 1)), r, z1 - z0).Shape();
}

inline TopoDS_Shape cut(const TopoDS_Shape& a, const TopoDS_Shape& b) { return BRepAlgoAPI_Cut(a, b).Shape(); }
inline TopoDS_Shape fuse(const TopoDS_Shape& a, const TopoDS_Shape& b) { return BRepAlgoAPI_Fuse(a, b).Shape(); }

// One assembly named `root` holding the parts as components (identity placements), in mm: the
// library's writer (cad/step_writer.hpp), false when it refuses.
inline bool write_step_assembly(const std::string& path, const std::string& root, const std::vector<StepPart>& parts) {
    try {
        asmplan::write_step_assembly(path, root, parts);
    } catch (const InputError&) {
        return false;
    }
    return true;
}

}  // namespace asmplan::testing
