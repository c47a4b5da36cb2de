// SPDX-License-Identifier: Apache-2.0
// Reading a STEP assembly (AP203, AP214, AP242) with OpenCASCADE's XCAF reader into a
// CadAssembly: the product tree, one part per leaf instance, each meshed in the assembly frame.
#pragma once

#include <optional>
#include <string>

#include "cad/cad_model.hpp"
#include "model/direction.hpp"
#include "util/child_process.hpp"

namespace asmplan {

struct StepReadOptions {
    // Chord height of the meshes, mm. It must stay below the tolerance of the constraint
    // derivation, so that two coincident curved faces (a bolt in its hole) are not taken to
    // overlap by more than their meshing error.
    double linear_deflection = 0.02;
    double angular_deflection = 0.3;  // radians
    // A part wider than this is refused before it is meshed: the product file's bound on
    // positions, 100 m.
    double max_part_size = 1e5;  // mm
    // The child process that reads the file: its time and its memory.
    ChildLimits limits;
    // Millimetres per unit to read the file's values in, instead of the unit it declares (a file
    // that declares inches around millimetre values); none: the file's own.
    std::optional<double> length_unit_mm;
    // The file's axis that points up, turned onto +z: the product's directions, its mounting
    // positions and gravity are in the turned frame.
    Direction up = Direction::PlusZ;
    // The code page of names written as raw 8-bit bytes (ISO 10303-21 wants \X2\ escapes; some
    // systems write their Windows code page): one of step_codepages().
    std::string codepage = "utf8";
};

// Throws IoError when the file cannot be read, ParseError when it is not STEP, outside the
// bounds of cad/step_part21.hpp, or unreadable to OpenCASCADE (a fault, the time or memory limit
// of its child process), and ValidationError (naming the part) for a leaf with no solid, a
// broken shape, a part wider than max_part_size or one that cannot be meshed.
CadAssembly read_step_file(const std::string& path, const StepReadOptions& options = {});

// True for the extensions asmplan takes as STEP: .step, .stp (any case).
bool is_step_path(const std::string& path);

}  // namespace asmplan
