// SPDX-License-Identifier: Apache-2.0
// Parts that overlap in the assembled state (issue 29, item 2), found on the meshes and
// classified, so that a modelling habit (a screw in a hole modelled at the thread's minor
// diameter, a press fit, a fillet under a head in a sharp-edged hole) does not make two parts
// block each other in every direction and the whole product infeasible.
#pragma once

#include <atomic>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "cad/cad_model.hpp"
#include "cad/shape_analysis.hpp"
#include "model/direction.hpp"
#include "model/product.hpp"

namespace asmplan {

enum class OverlapKind {
    Thread,    // coaxial cylinders, the inner one wider than the hole, a threaded fastener among the two
    PressFit,  // the same without a threaded fastener: a pin, a bearing on its shaft
    Contact,   // no thicker than the overlap tolerance: taken as touching
    Defect,    // anything else: a modelling error, reported with its volume
};
std::string_view to_string(OverlapKind kind);

struct Overlap {
    int first = 0, second = 0;  // 0-based parts; for a fit, first is the inner one (the shaft)
    OverlapKind kind = OverlapKind::Defect;
    // The overlap's volume (mm^3), with both parts shrunk by half the sweep's tolerance,
    // measured on a grid of at most 64 x 64 columns across the two parts' common box.
    double volume = 0;
    // The least shrink (mm, half of it on each part) that parts the two, found by bisection to
    // 0.1 % of the search range; 0 when even half the smaller part's thinnest extent does not.
    double depth = 0;
    // For a fit: the common axis (unit), the middle of the shaft's cylinder on it, the shaft's
    // and the hole's radius and the shaft cylinder's length.
    Vec3 axis{0, 0, 0}, axis_point{0, 0, 0};
    double shaft_radius = 0, hole_radius = 0, shaft_length = 0;
};

// What was decided, as the import summary says it ("slides along its axis (0, 0, 1)").
std::string describe_decision(const Overlap& overlap);

struct OverlapOptions {
    double tolerance = 0.1;      // the sweep's: closer surfaces touch
    double contact_depth = 0.3;  // mm: an overlap no thicker is contact
    int threads = 0;
    const std::atomic<bool>* stop = nullptr;
};

// The pairs that overlap: among those the sweep found blocking each other in every direction
// it tried (a necessary condition), those whose shrunk meshes intersect or one holds the other.
std::vector<Overlap> find_overlaps(const CadAssembly& assembly, const std::vector<TriangleMesh>& meshes,
                                   const std::map<Direction, IntMatrix>& removal, const std::vector<ShapeGuess>& guesses,
                                   const OverlapOptions& options);

// The sweep again for each overlapping pair, without the overlap: a fit's shaft is narrowed to
// its hole over the cylinder's length, so it slides along the axis as far as the rest of the
// two parts lets it; a contact or a defect is swept with both shrunk by its depth; a defect of
// no depth (one part inside the other) is left blocking neither way, and said so.
void resolve_overlaps(const std::vector<Overlap>& overlaps, const std::vector<TriangleMesh>& meshes,
                      const OverlapOptions& options, std::map<Direction, IntMatrix>& removal);

}  // namespace asmplan
