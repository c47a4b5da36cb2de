// SPDX-License-Identifier: Apache-2.0
// The bounds a STEP file must keep before OpenCASCADE sees it. The exchange structure (ISO
// 10303-21) is scanned once, without recursion and in time linear in the file: its syntax, how
// deep its parameter lists nest, how many entities it holds, whether every entity it refers to
// is there, whether its numbers are finite, its units (ISO 10303-41: an SI prefix and name, or
// a conversion factor that is finite and positive) and the size of the model they give in
// millimetres. A file outside them is refused here with its line and entity named; inside them,
// OpenCASCADE neither recurses without end nor meshes a part a kilometre wide at 0.02 mm.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace asmplan {

struct StepBounds {
    // Deep enough for any schema's nesting (a B-spline surface's control points are 3 levels
    // inside its record); 200,000 levels overflowed OpenCASCADE's recursive parser.
    int max_nesting = 64;
    // About what a 256 MiB file (util/file.hpp's limit) holds: 4 M entities.
    std::size_t max_entities = 4'000'000;
    // No point or radius farther: 100 km. Real files hold construction points far beyond their
    // parts (a SolidWorks file here one 380 m out), so the parts' own size is bounded after
    // OpenCASCADE reads their shapes and before they are meshed (cad/step_reader).
    double max_coordinate_mm = 1e8;
    // A model smaller than this is one whose unit was written wrongly (nanometres for mm).
    double min_extent_mm = 1e-2;
    // A conversion factor or a transformation's scale outside [1e-3, 1e3] of its unit.
    double max_scale = 1e3;
    // No number a CAD model holds is larger, in whatever unit.
    double max_number = 1e9;
};

struct StepScan {
    std::size_t entities = 0;
    int deepest_nesting = 0;
    std::vector<double> length_units_mm;  ///< millimetres per length unit, one per unit declared
    double extent_mm = 0;  ///< the widest span of the model's points (construction points included), in its largest unit
    double largest_coordinate_mm = 0;
};

/// Throws ParseError "SOURCE:LINE: ..." naming the entity (#id) for a file outside `bounds`.
StepScan scan_step_part21(const std::string& text, const std::string& source, const StepBounds& bounds = {});

}  // namespace asmplan
