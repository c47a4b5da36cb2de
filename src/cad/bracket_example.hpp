// SPDX-License-Identifier: Apache-2.0
// The project's own CAD example: an angle bracket bolted to a base plate with two M8 bolts and
// two hexagon nuts, modelled parametrically with OpenCASCADE and written as a STEP assembly.
// It is what `make demo` and the CAD tests import, so no published CAD file is shipped.
//
// The dimensions follow ISO 4762 / ISO 4032 loosely (M8: 8 mm shank, 13 mm across the nut's
// flats, 6.5 mm nut height) and ISO 273's medium clearance hole (9 mm); the bolt heads are
// cylinders and the threads are not modelled, as a CAD designer would draw a simplified bolt.
#pragma once

#include <string>

namespace asmplan {

/// Millimetres. The plate lies on z = 0 (its top at plate_thickness), the bracket's foot on
/// the plate, the bolts through both with their heads on the foot, the nuts under the plate.
struct BracketExample {
    double plate_length = 120, plate_width = 80, plate_thickness = 10;
    double foot_length = 100, foot_width = 40, foot_thickness = 8;
    double web_height = 60, web_thickness = 8;
    double bolt_spacing = 60;  ///< between the two bolt axes, along x
    double shank_diameter = 8, clearance_hole = 9;
    double head_diameter = 13, head_height = 5.5;
    double nut_across_flats = 13, nut_height = 6.5;
    double shank_beyond_nut = 3.5;  ///< thread end past the nut
};

/// Writes the six-part assembly to `path` (parts base_plate, angle_bracket, bolt_M8 #1 and #2,
/// nut_M8 #1 and #2, root "bracket_assembly"). Throws IoError when it cannot be written,
/// UsageError for dimensions that do not fit together (a hole wider than the foot).
void write_bracket_example(const std::string& path, const BracketExample& dimensions = {});

}  // namespace asmplan
