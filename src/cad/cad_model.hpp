// SPDX-License-Identifier: Apache-2.0
// A CAD assembly as asmplan reads it: the product tree, one part per leaf instance with its
// placement and its surface as a triangle mesh in the assembly frame (mm), and what the
// geometry says about each part. Plain data with no OpenCASCADE type, so every layer above
// (the constraint derivation, the report's 3D view) can use it without the CAD kernel.
#pragma once

#include <array>
#include <optional>
#include <string>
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

struct CadAssembly {
    std::string source;        // the file read
    std::string root_name;
    std::vector<AssemblyNode> nodes;  // nodes[0] is the root
    std::vector<CadPart> parts;       // leaves, in the file's tree order
    double linear_deflection = 0;     // of the meshes, mm
};

/// The assembly as bytes and back (cad/cad_model_bytes.cpp): how the STEP reader's child
/// process hands its result to the caller. Decoding throws ParseError on bytes cut short.
std::string cad_assembly_to_bytes(const CadAssembly& assembly);
CadAssembly cad_assembly_from_bytes(const std::string& bytes);

}  // namespace asmplan
