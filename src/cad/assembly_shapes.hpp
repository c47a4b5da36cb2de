// SPDX-License-Identifier: Apache-2.0
// The product's parts as solids for the collision check (docs/workcell.md, "The parts in the
// check"): a CAD product's parts are their meshes; a part of a matrix product is a box of its
// length, breadth and height, or a cylinder of its diameter and height, from its attributes. Each
// solid is in the part's own frame: its origin the part's grasp point (the centre of its
// bounding box, where the tool's centre point takes it and where Part::mounting places it), its
// axes the assembly frame's. Where the parts stand in the cell at each move is
// collision/motion_parts.hpp's business.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "model/product.hpp"

namespace asmplan {

struct CadAssembly;

struct PartShape {
    std::vector<std::array<double, 3>> vertices;  ///< mm, in the part's frame
    std::vector<std::array<int, 3>> triangles;
    std::string from;  ///< "mesh" (its CAD mesh), "box" (length, breadth, height), "cylinder" (diameter, height)
};

struct AssemblyShapes {
    std::map<int, PartShape> parts;     ///< by part id; a part not here is not in the check
    std::map<int, std::string> names;   ///< every part's, by id, as a contact names it
    std::vector<std::string> unshaped;  ///< the parts without one (no mesh and no dimensions)
    /// Why none has one when that is the product's doing, not the parts'.
    std::string unshaped_reason;
    /// Every part has its mounting: the parts already in the fixture are in the check where they
    /// stand. Without a layout they would all stand at the fixture's origin, so only the part the
    /// robot carries is checked.
    bool laid_out = false;
    /// Where each item of each part goes in the assembly frame (Part::mounting), by part id.
    std::map<int, std::vector<std::array<double, 3>>> mounting;
    /// The product's contact matrix (Product::contact): the mates a part may touch as it goes in.
    /// Empty: the product names no contacts, and every part already placed may be a mate.
    IntMatrix mates;
    bool mate(int part, int other) const;
};

// A box of edge lengths `size` centred at the origin, as twelve triangles.
PartShape box_shape(const std::array<double, 3>& size);
// A cylinder of `diameter` along z, `height` long, centred at the origin: a prism of 24 sides
// around it, so that the prism holds the whole cylinder.
PartShape cylinder_shape(double diameter, double height);

// The solids of `product`'s parts: from `geometry` (the product's STEP file as read) when it is
// given and has as many parts, else from each part's attributes. A product `asmplan import-cad`
// wrote gives its parts' sizes in each part's own axes, not the assembly's: without its meshes
// none of its parts has a shape.
AssemblyShapes assembly_shapes(const Product& product, const CadAssembly* geometry = nullptr);

}  // namespace asmplan
