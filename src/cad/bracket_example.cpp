// SPDX-License-Identifier: Apache-2.0
#include "cad/bracket_example.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <gp_Ax2.hxx>

#include "cad/step_writer.hpp"
#include "util/errors.hpp"

namespace asmplan {

namespace {

TopoDS_Shape box(double x0, double y0, double z0, double x1, double y1, double z1) {
    return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
}

TopoDS_Shape cylinder_z(double x, double y, double z0, double z1, double diameter) {
    return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, z0), gp_Dir(0, 0, 1)), diameter / 2, z1 - z0).Shape();
}

// A hexagonal prism along z, two flats parallel to x.
TopoDS_Shape hexagon_z(double x, double y, double z0, double z1, double across_flats) {
    const double corner = across_flats / std::sqrt(3.0);  // centre to corner
    BRepBuilderAPI_MakePolygon polygon;
    for (int k = 0; k < 6; ++k) {
        const double angle = std::numbers::pi / 3 * k;
        polygon.Add(gp_Pnt(x + corner * std::cos(angle), y + corner * std::sin(angle), z0));
    }
    polygon.Close();
    const TopoDS_Face face = BRepBuilderAPI_MakeFace(polygon.Wire()).Face();
    return BRepPrimAPI_MakePrism(face, gp_Vec(0, 0, z1 - z0)).Shape();
}

TopoDS_Shape cut(const TopoDS_Shape& a, const TopoDS_Shape& b) { return BRepAlgoAPI_Cut(a, b).Shape(); }
TopoDS_Shape fuse(const TopoDS_Shape& a, const TopoDS_Shape& b) { return BRepAlgoAPI_Fuse(a, b).Shape(); }

void require(bool condition, const std::string& what) {
    if (!condition) throw UsageError("bracket example: " + what);
}

}  // namespace

void write_bracket_example(const std::string& path, const BracketExample& d) {
    for (const double v : {d.plate_length, d.plate_width, d.plate_thickness, d.foot_length, d.foot_width, d.foot_thickness,
                           d.web_height, d.web_thickness, d.bolt_spacing, d.shank_diameter, d.clearance_hole, d.head_diameter,
                           d.head_height, d.nut_across_flats, d.nut_height, d.shank_beyond_nut})
        require(std::isfinite(v) && v > 0 && v < 10000,
                fmt::format("every dimension is a positive length under 10 m; got {}", v));
    require(d.clearance_hole > d.shank_diameter, "the clearance hole must be wider than the shank");
    require(d.head_diameter > d.clearance_hole && d.nut_across_flats > d.clearance_hole,
            "the head and the nut must cover the hole");
    require(d.foot_length <= d.plate_length && d.foot_width <= d.plate_width, "the bracket's foot must fit on the plate");
    require(d.bolt_spacing + d.head_diameter < d.foot_length, "both bolt heads must sit on the foot");
    require(d.head_diameter / 2 < d.foot_width / 2 - d.web_thickness, "the bolt heads must clear the bracket's web");
    require(d.nut_across_flats < d.bolt_spacing, "the nuts must not touch each other");

    const double centre_x = d.plate_length / 2, centre_y = d.plate_width / 2;
    const double foot_x0 = centre_x - d.foot_length / 2, foot_x1 = centre_x + d.foot_length / 2;
    const double foot_y0 = centre_y - d.foot_width / 2, foot_y1 = centre_y + d.foot_width / 2;
    const double foot_top = d.plate_thickness + d.foot_thickness;
    const double axes[2] = {centre_x - d.bolt_spacing / 2, centre_x + d.bolt_spacing / 2};

    TopoDS_Shape plate = box(0, 0, 0, d.plate_length, d.plate_width, d.plate_thickness);
    TopoDS_Shape bracket = fuse(box(foot_x0, foot_y0, d.plate_thickness, foot_x1, foot_y1, foot_top),
                                box(foot_x0, foot_y1 - d.web_thickness, foot_top, foot_x1, foot_y1, foot_top + d.web_height));
    for (const double x : axes) {
        plate = cut(plate, cylinder_z(x, centre_y, -1, d.plate_thickness + 1, d.clearance_hole));
        bracket = cut(bracket, cylinder_z(x, centre_y, d.plate_thickness - 1, foot_top + 1, d.clearance_hole));
    }
    std::vector<StepPart> parts{{"base_plate", plate}, {"angle_bracket", bracket}};
    for (int k = 0; k < 2; ++k) {
        const double x = axes[k];
        const TopoDS_Shape bolt = fuse(cylinder_z(x, centre_y, foot_top, foot_top + d.head_height, d.head_diameter),
                                       cylinder_z(x, centre_y, -d.nut_height - d.shank_beyond_nut, foot_top, d.shank_diameter));
        parts.push_back({fmt::format("bolt_M8 #{}", k + 1), bolt});
    }
    for (int k = 0; k < 2; ++k) {
        const double x = axes[k];
        // The nut's bore is the shank's diameter: the two touch, as the thread's flanks do.
        const TopoDS_Shape nut = cut(hexagon_z(x, centre_y, -d.nut_height, 0, d.nut_across_flats),
                                     cylinder_z(x, centre_y, -d.nut_height - 1, 1, d.shank_diameter));
        parts.push_back({fmt::format("nut_M8 #{}", k + 1), nut});
    }
    write_step_assembly(path, "bracket_assembly", parts);
}

}  // namespace asmplan
