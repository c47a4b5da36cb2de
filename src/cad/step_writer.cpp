// SPDX-License-Identifier: Apache-2.0
#include "cad/step_writer.hpp"

#include <fmt/format.h>

#include <filesystem>

#include <Interface_Static.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <TCollection_ExtendedString.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include "cad/quiet_messenger.hpp"
#include "util/errors.hpp"
#include "util/file.hpp"

namespace asmplan {

void write_step_assembly(const std::string& path, const std::string& root, const std::vector<StepPart>& parts) {
    check_output_path(path);
    const QuietMessenger quiet;
    Handle(TDocStd_Document) doc;
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
    Handle(XCAFDoc_ShapeTool) tool = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    TDF_Label assembly = tool->NewShape();
    // Names are UTF-8; the STEP writer encodes what is not ASCII as ISO 10303-21 escapes.
    TDataStd_Name::Set(assembly, TCollection_ExtendedString(root.c_str(), true));
    for (const StepPart& p : parts) {
        TDF_Label definition = tool->AddShape(p.shape, false);
        TDataStd_Name::Set(definition, TCollection_ExtendedString(p.name.c_str(), true));
        TDF_Label component = tool->AddComponent(assembly, definition, TopLoc_Location());
        TDataStd_Name::Set(component, TCollection_ExtendedString(p.name.c_str(), true));
    }
    tool->UpdateAssemblies();
    Interface_Static::SetCVal("write.step.unit", "MM");
    STEPCAFControl_Writer writer;
    const bool transferred = writer.Transfer(doc, STEPControl_AsIs);
    // Written beside the target and renamed over it: a reader never sees half a file.
    const std::string temporary = path + ".tmp.step";
    const bool written = transferred && writer.Write(temporary.c_str()) == IFSelect_RetDone;
    XCAFApp_Application::GetApplication()->Close(doc);
    std::error_code ec;
    if (!written) {
        std::filesystem::remove(temporary, ec);
        throw IoError(fmt::format("{}: OpenCASCADE could not write the STEP file", path));
    }
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        std::filesystem::remove(temporary, ec);
        throw IoError(fmt::format("{}: cannot write: {}", path, ec.message()));
    }
}

}  // namespace asmplan
