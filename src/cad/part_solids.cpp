// SPDX-License-Identifier: Apache-2.0
// Topology traversal as in OpenCASCADE's TopExp_Explorer with an "avoid" type (a shell outside
// every solid, a face outside every shell); sewing by BRepBuilderAPI_Sewing, and a closed shell
// made a solid by BRepBuilderAPI_MakeSolid, oriented outwards by BRepLib::OrientClosedSolid.
#include "cad/part_solids.hpp"

#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>

#include <cmath>
#include <vector>

namespace asmplan {

namespace {

double volume_of(const TopoDS_Shape& shape) {
    GProp_GProps props;
    BRepGProp::VolumeProperties(shape, props);
    return std::abs(props.Mass());
}

// A solid holds material when its volume is more than a cube of a micrometre: a solid of no
// volume is a construction artefact (a degenerate body, a solid of one face).
constexpr double least_volume = 1e-9;  // mm^3

// The solid a closed shell bounds, oriented outwards; null when it bounds no volume.
TopoDS_Shape solid_of(const TopoDS_Shell& shell) {
    BRepBuilderAPI_MakeSolid maker(shell);
    if (!maker.IsDone()) return {};
    TopoDS_Solid solid = maker.Solid();
    BRepLib::OrientClosedSolid(solid);
    if (volume_of(solid) <= least_volume) return {};
    return solid;
}

}  // namespace

PartSolids part_solids(const TopoDS_Shape& shape, double sewing_tolerance) {
    PartSolids out;
    if (shape.IsNull()) return out;
    BRep_Builder builder;
    TopoDS_Compound compound;
    builder.MakeCompound(compound);
    const auto keep = [&](const TopoDS_Shape& solid) {
        builder.Add(compound, solid);
        ++out.count;
    };
    for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) {
        if (volume_of(e.Current()) > least_volume) keep(e.Current());
        else ++out.skipped.empty_solids;
    }
    // Shells outside every solid: closed ones bound a volume; the faces of open ones join the
    // loose faces, which may close a volume together.
    std::vector<TopoDS_Shape> loose;
    for (TopExp_Explorer e(shape, TopAbs_SHELL, TopAbs_SOLID); e.More(); e.Next()) {
        const TopoDS_Shell& shell = TopoDS::Shell(e.Current());
        if (BRep_Tool::IsClosed(shell)) {
            if (const TopoDS_Shape solid = solid_of(shell); !solid.IsNull()) {
                keep(solid);
                ++out.skipped.sewn_solids;
                continue;
            }
        }
        for (TopExp_Explorer f(shell, TopAbs_FACE); f.More(); f.Next()) loose.push_back(f.Current());
    }
    for (TopExp_Explorer e(shape, TopAbs_FACE, TopAbs_SHELL); e.More(); e.Next()) loose.push_back(e.Current());
    if (!loose.empty()) {
        BRepBuilderAPI_Sewing sewing(sewing_tolerance);
        for (const TopoDS_Shape& face : loose) sewing.Add(face);
        sewing.Perform();
        const TopoDS_Shape sewn = sewing.SewedShape();
        int faces_kept = 0;
        for (TopExp_Explorer e(sewn, TopAbs_SHELL); e.More(); e.Next()) {
            const TopoDS_Shell& shell = TopoDS::Shell(e.Current());
            if (!BRep_Tool::IsClosed(shell)) continue;
            const TopoDS_Shape solid = solid_of(shell);
            if (solid.IsNull()) continue;
            keep(solid);
            ++out.skipped.sewn_solids;
            for (TopExp_Explorer f(shell, TopAbs_FACE); f.More(); f.Next()) ++faces_kept;
        }
        int faces = 0;
        for (TopExp_Explorer e(sewn, TopAbs_FACE); e.More(); e.Next()) ++faces;
        out.skipped.open_faces += std::max(0, faces - faces_kept);
    }
    for (TopExp_Explorer e(shape, TopAbs_EDGE, TopAbs_FACE); e.More(); e.Next()) ++out.skipped.free_curves;
    for (TopExp_Explorer e(shape, TopAbs_VERTEX, TopAbs_EDGE); e.More(); e.Next()) ++out.skipped.free_points;
    if (out.count > 0) out.solids = compound;
    return out;
}

}  // namespace asmplan
