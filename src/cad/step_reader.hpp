// SPDX-License-Identifier: Apache-2.0
// Reading a STEP assembly (AP203, AP214, AP242) with OpenCASCADE's XCAF reader into a
// CadAssembly: the product tree, one part per leaf instance, each meshed in the assembly frame.
#pragma once

#include <string>

#include "cad/cad_model.hpp"

namespace asmplan {

struct StepReadOptions {
    // Chord height of the meshes, mm. It must stay below the tolerance of the constraint
    // derivation, so that two coincident curved faces (a bolt in its hole) are not taken to
    // overlap by more than their meshing error.
    double linear_deflection = 0.02;
    double angular_deflection = 0.3;  // radians
};

// Throws IoError when the file cannot be read, ParseError when it is not STEP, and
// ValidationError (naming the part) for a leaf with no solid, a broken shape or a shape that
// cannot be meshed.
CadAssembly read_step_file(const std::string& path, const StepReadOptions& options = {});

// True for the extensions asmplan takes as STEP: .step, .stp (any case).
bool is_step_path(const std::string& path);

}  // namespace asmplan
