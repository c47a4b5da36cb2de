// SPDX-License-Identifier: Apache-2.0
// From a STEP assembly to an asmplan product: the product tree read, interference derived by
// assembly-by-disassembly, contact, the fastening precedence of threaded joints, part
// attributes for tool selection, subassemblies from the tree. The product is the same kind of
// value as a hand-written file, with provenance saying what was derived and how.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "cad/cad_model.hpp"
#include "cad/overlaps.hpp"
#include "cad/step_reader.hpp"
#include "model/direction.hpp"
#include "model/product.hpp"

namespace asmplan {

enum class SubassemblyLevel { Top, Lowest, None };

struct CadImportOptions {
    double tolerance = 0.1;            // mm: closer surfaces touch, smaller overlaps slide
    double default_density = 7.85e-6;  // kg/mm^3 (steel) for parts whose file gives no material
    std::string base_part;             // a part name; empty: the part of largest volume
    std::vector<Direction> directions{all_directions.begin(), all_directions.end()};
    int threads = 0;                   // 0: the machine's cores
    SubassemblyLevel subassemblies = SubassemblyLevel::Top;
    StepReadOptions mesh;
    // mm: parts that overlap in the assembled state by no more than this are taken as touching
    // (cad/overlaps.hpp); thicker overlaps that are no thread or press fit are defects.
    double overlap_tolerance = 0.3;
};

// A nut (or any part with a threaded hole) on a bolt, screw or rod: coaxial cylinders of one
// diameter. In assembly the nut comes after its shaft.
struct ThreadedJoint {
    int nut = 0;    // 0-based part indices
    int shaft = 0;
    double diameter = 0;
};

struct CadImport {
    Product product;
    CadAssembly assembly;
    // removal[r][i][j] = 1: part i, moved out along r, sweeps through part j (0-based).
    std::map<Direction, IntMatrix> removal;
    std::vector<ThreadedJoint> threaded;
    // Parts that overlap in the assembled state, each classified and swept without its overlap.
    std::vector<Overlap> overlaps;
    // Precedences from threads: each nut after its shaft, each screw after the part it is in.
    std::size_t fastening_precedences = 0;
    double read_seconds = 0, sweep_seconds = 0, overlap_seconds = 0, contact_seconds = 0;
    // What a user should look at before planning: a size implausible in the file's unit.
    std::vector<std::string> warnings;
};

// Whether this build reads STEP files (cmake -DASMPLAN_WITH_CAD=ON, the default). Without
// it, import_cad and read_step_file throw UsageError saying so (cad/cad_unavailable.cpp).
bool cad_support_built();

// Throws what read_step_file throws, and UsageError for a bad option (an unknown base part,
// a non-positive tolerance or density).
CadImport import_cad(const std::string& path, const CadImportOptions& options = {});

std::string_view to_string(SubassemblyLevel level);
std::optional<SubassemblyLevel> parse_subassembly_level(std::string_view text);

}  // namespace asmplan
