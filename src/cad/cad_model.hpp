// SPDX-License-Identifier: Apache-2.0
// A CAD assembly as asmplan reads it: the product tree, one part per leaf instance with its
// placement and its surface as a triangle mesh in the assembly frame (mm), and what the
// geometry says about each part. Plain data with no OpenCASCADE type, so every layer above
// (the constraint derivation, the report's 3D view) can use it without the CAD kernel.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace asmplan {

using Vec3 = std::array<double, 3>;

struct Box3 {
    Vec3 min{0, 0, 0}, max{0, 0, 0};
    bool empty = true;
    void add(const Vec3& p);
    double extent(int axis) const { return empty ? 0.0 : max[axis] - min[axis]; }
};

// A closed surface made of triangles, wound counter-clockwise seen from outside. Each triangle
// remembers the B-rep face it was cut from, so the faces' normals and shapes survive meshing.
struct TriangleMesh {
    std::vector<Vec3> vertices;
    std::vector<std::array<int, 3>> triangles;
    std::vector<int> triangle_face;  // per triangle, an index into the part's faces
    Box3 bounds() const;
};

// A cylindrical face found by fitting its mesh (a B-spline face counts when it is a cylinder):
// the axis, the radius and whether the material is inside (a shaft) or outside (a hole).
struct CylinderFace {
    Vec3 origin{0, 0, 0};  // a point of the axis, mid-way along the face
    Vec3 axis{0, 0, 1};    // unit
    double radius = 0;
    double length = 0;     // extent along the axis
    bool hole = false;
    double area = 0;
};

// A 4x4 rigid placement, row-major 3x4 (rotation | translation), mm.
using Placement = std::array<double, 12>;

struct CadPart {
    std::string name;          // unique within the assembly (the leaf instance name, lengthened by its parents when repeated)
    std::string instance_path; // root/.../leaf, the instance names of the product tree
    std::string product_name;  // the part's definition, shared by its instances (e.g. "nut")
    std::vector<int> ancestors;  // indices into CadAssembly::nodes, root first
    Placement placement{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
    TriangleMesh mesh;         // assembly frame
    double volume = 0;         // mm^3
    double area = 0;           // mm^2
    Vec3 local_size{0, 0, 0};  // bounding box of the part in its own frame, mm
    double planar_area = 0;    // of planar faces
    std::vector<CylinderFace> cylinders;  // assembly frame
    std::optional<double> density;        // kg/mm^3, from the file's material when it has one
    std::string material;
};

// A node of the product tree: an instance of an assembly (the root included).
struct AssemblyNode {
    std::string name;          // instance name ("l-bracket-assembly_1"); the root's product name
    std::string path;
    int parent = -1;
    int depth = 0;
};

// What the reader left out of the parts' shapes, and the solids it made (cad/part_solids.hpp),
// counted once per part definition.
struct SkippedGeometry {
    int empty_solids = 0;      // solids of no volume
    int open_faces = 0;        // faces that close no volume: construction and cosmetic surfaces
    int free_curves = 0;       // edges outside every face: datum axes, sketches, wireframes
    int free_points = 0;       // vertices outside every edge: datum points
    int reference_leaves = 0;  // leaves of the product tree with no face at all, skipped whole
    int surface_leaves = 0;    // leaves of faces that close no volume beside a solid body, skipped whole
    int sewn_solids = 0;       // solids made from closed shells or sewn faces (kept, not skipped)
    int coarse_faces = 0;      // faces the mesher triangulated only in a coarser pass (kept)

    SkippedGeometry& operator+=(const SkippedGeometry& o) {
        empty_solids += o.empty_solids;
        open_faces += o.open_faces;
        free_curves += o.free_curves;
        free_points += o.free_points;
        reference_leaves += o.reference_leaves;
        surface_leaves += o.surface_leaves;
        sewn_solids += o.sewn_solids;
        coarse_faces += o.coarse_faces;
        return *this;
    }
};

struct CadAssembly {
    std::string source;        // the file read
    std::string root_name;
    std::vector<AssemblyNode> nodes;  // nodes[0] is the root
    std::vector<CadPart> parts;       // leaves, in the file's tree order
    double linear_deflection = 0;     // of the meshes, mm
    SkippedGeometry skipped;
    // Millimetres per length unit the file assigns to its geometry (cad/step_part21.hpp's scan):
    // 25.4 for a file in inches; empty when it assigns none (read as millimetres).
    std::vector<double> file_length_units_mm;
    // Millimetres per unit of the file's values as they were read: the file's unit, or the one
    // the reader was told to take instead (StepReadOptions::length_unit_mm).
    double length_unit_mm = 1;
    bool length_unit_overridden = false;
    // What the reader noticed that a user should know (names in an 8-bit code page read as UTF-8).
    std::vector<std::string> warnings;
};

/// The file's length unit as a reader says it: "millimetre", "inch (25.4 mm)", "0.5 mm".
std::string describe_length_unit(double millimetres);
/// The code pages the STEP reader decodes a file's 8-bit names in ("utf8", "cp1251", ...).
const std::vector<std::string_view>& step_codepages();
/// A length unit by its name (mm, cm, m, in or inch, ft, um) in millimetres; none for another word.
std::optional<double> parse_length_unit(std::string_view text);

/// The assembly as bytes and back (cad/cad_model_bytes.cpp): how the STEP reader's child
/// process hands its result to the caller. Decoding throws ParseError on bytes cut short.
std::string cad_assembly_to_bytes(const CadAssembly& assembly);
CadAssembly cad_assembly_from_bytes(const std::string& bytes);

}  // namespace asmplan
