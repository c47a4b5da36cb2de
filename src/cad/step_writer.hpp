// SPDX-License-Identifier: Apache-2.0
// Writes an assembly of solids as one STEP file (AP214, OpenCASCADE's XCAF writer): a root
// assembly whose components are the parts, each with its name, in millimetres. What the
// project's own CAD examples and the import tests are written with.
#pragma once

#include <string>
#include <vector>

#include <TopoDS_Shape.hxx>

namespace asmplan {

struct StepPart {
    std::string name;
    TopoDS_Shape shape;  ///< in the assembly frame (the components get identity placements)
};

/// Throws IoError when the file cannot be written; the file appears whole or not at all.
void write_step_assembly(const std::string& path, const std::string& root, const std::vector<StepPart>& parts);

}  // namespace asmplan
