// SPDX-License-Identifier: Apache-2.0
// What a part's mesh says about it: its planar and cylindrical faces (fitted, so that B-spline
// faces which are cylinders count), a shape class for gripper selection, and a fastener guess
// from the name and the shape, with the sizes a tool needs. Every value here is a guess from the
// geometry; the importer marks it as derived.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cad/cad_model.hpp"

namespace asmplan {

// Fills part.cylinders and part.planar_area from the mesh. `fit_tolerance` (mm) is how far a
// face's vertices may lie from the fitted cylinder (a few times the mesh deflection).
void analyse_faces(CadPart& part, double fit_tolerance);

struct ShapeGuess {
    std::string shape;                  // cuboidal, cylindrical, disc_shaped, flat, spherical, others
    std::optional<std::string> fastener;  // bolt, screw, nut, washer, rivet, pin
    std::string fastener_reason;        // "name", "shape" or "name and shape"
    std::optional<double> diameter;     // mm: a shaft's diameter, a nut's or washer's hole
    std::optional<double> head_size;    // mm: across a head's or nut's (narrow) flats, or its diameter
    std::optional<double> head_size_2;  // mm: across the wide flats of a rectangular nut
    std::optional<std::string> head_type;  // hexagonal, square, ...
    std::optional<int> main_cylinder;   // index into part.cylinders: the fastener's axis
    double length = 0, breadth = 0, height = 0;  // mm, the local box sorted largest first
};

ShapeGuess guess_shape(const CadPart& part);

// A name's words, lowercase, split at anything but letters ("hex-bolt_2" -> hex, bolt).
std::vector<std::string> name_words(const std::string& name);

}  // namespace asmplan
