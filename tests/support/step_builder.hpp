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
#include <STEPCAFControl_Writer.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopoDS_Shape.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Ax2.hxx>

namespace asmplan::testing {

struct StepPart {
    std::string name;
    TopoDS_Shape shape;  // in the assembly frame
};

inline TopoDS_Shape box(double x0, double y0, double z0, double x1, double y1, double z1) {
    return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
}

// A cylinder of radius r along z from z0 to z1, centred on (x, y).
inline TopoDS_Shape cylinder_z(double x, double y, double z0, double z1, double r) {
    return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, z0), gp_Dir(0, 0, 1)), r, z1 - z0).Shape();
}

inline TopoDS_Shape cut(const TopoDS_Shape& a, const TopoDS_Shape& b) { return BRepAlgoAPI_Cut(a, b).Shape(); }
inline TopoDS_Shape fuse(const TopoDS_Shape& a, const TopoDS_Shape& b) { return BRepAlgoAPI_Fuse(a, b).Shape(); }

// One assembly named `root` holding the parts as components (identity placements), in mm.
inline bool write_step_assembly(const std::string& path, const std::string& root, const std::vector<StepPart>& parts) {
    Handle(TDocStd_Document) doc;
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
    Handle(XCAFDoc_ShapeTool) tool = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    TDF_Label assembly = tool->NewShape();
    TDataStd_Name::Set(assembly, root.c_str());
    for (const StepPart& p : parts) {
        TDF_Label definition = tool->AddShape(p.shape, false);
        TDataStd_Name::Set(definition, p.name.c_str());
        TDF_Label component = tool->AddComponent(assembly, definition, TopLoc_Location());
        TDataStd_Name::Set(component, p.name.c_str());
    }
    tool->UpdateAssemblies();
    STEPCAFControl_Writer writer;
    if (!writer.Transfer(doc, STEPControl_AsIs)) return false;
    const bool written = writer.Write(path.c_str()) == IFSelect_RetDone;
    XCAFApp_Application::GetApplication()->Close(doc);
    return written;
}

}  // namespace asmplan::testing
