// SPDX-License-Identifier: Apache-2.0
// A still picture of an assembled CAD product, drawn by asmplan itself: the picture a printed
// report shows where the page shows the 3D view (a WebGL canvas prints blank or black), and what
// a browser without WebGL shows instead.
//
// A z-buffer rasteriser (Foley, van Dam et al., Computer Graphics: Principles and Practice,
// 2nd ed., section 15.4): each triangle is projected through a pinhole camera, its pixels are
// those whose centres lie inside it, and the depth kept per pixel is 1/z, which is linear in
// screen space (perspective-correct). Shading is flat and two-sided, ambient plus one directional
// light, as the 3D view lights its scene; where two parts meet on the picture a dark line is drawn,
// so parts of the same colour stay apart.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "cad/cad_model.hpp"
#include "report/png.hpp"

namespace asmplan {

/// A turntable camera around a target: the 3D view opens with it and the still uses it, so the
/// picture on paper is the view on screen before it is turned.
struct TurntableView {
    double yaw = -0.9;             // radians, about +z, from +x
    double pitch = 0.55;           // radians above the xy plane
    double distance_factor = 2.6;  // distance from the target in units of the assembly's largest extent
    double vertical_fov_degrees = 35;
};

struct Camera {
    Vec3 eye{0, 0, 0}, target{0, 0, 1}, up{0, 0, 1};
    double vertical_fov_degrees = 35;
};

/// The camera of `view` looking at the centre of `bounds` (an empty box: the origin, size 1).
Camera turntable_camera(const Box3& bounds, const TurntableView& view = {});

using Rgb = std::array<std::uint8_t, 3>;

/// The parts in their assembled places, part k in colours[k % size], on a light grey ground.
/// Throws std::invalid_argument for a non-positive size or no colours.
RgbImage render_still(const std::vector<const TriangleMesh*>& meshes, const std::vector<Rgb>& colours, const Camera& camera,
                      int width, int height);

}  // namespace asmplan
