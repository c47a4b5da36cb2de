// SPDX-License-Identifier: Apache-2.0
// A STEP assembly in, a product out (cad/cad_import.hpp): the options as a user gives them
// (names and words, checked here once), for the command line's `import-cad` and Python's
// import_cad(). plan, solve, check and report read a STEP file with these defaults
// (planning/sources.hpp).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cad/cad_import.hpp"

namespace asmplan {

struct CadImportRequest {
    std::string path;
    CadImportOptions options;
    std::vector<std::string> directions;  ///< "+x" ...; empty: the options' (all six)
    std::string subassemblies = "top";    // top, lowest or none: which level of the product tree
    std::string unit;                     ///< mm, cm, m, in, ft, um in place of the file's; empty: the file's
    std::string up = "+z";                ///< the file's axis that points up
    std::string codepage = "utf8";        ///< of names written as raw 8-bit bytes (cad::step_codepages)
};

struct CadImportOutcome {
    std::string file;
    Product product;  ///< valid (require_valid)
    std::size_t fastening_precedences = 0;
    SkippedGeometry skipped;  ///< reference geometry left out, solids sewn (cad/part_solids.hpp)
    double read_seconds = 0, sweep_seconds = 0, overlap_seconds = 0, contact_seconds = 0;
    /// Each overlap of the assembled state: its parts, class, volume, depth and what was decided.
    nlohmann::json overlaps = nlohmann::json::array();
    std::string length_unit;            ///< as the provenance says it
    std::vector<std::string> warnings;  ///< sizes implausible in the unit read
};

/// Throws RequestError naming `directions`, `subassemblies`, `unit`, `up`, `codepage`, `tolerance`, `density` or `base`
/// for a bad option, and the STEP reader's errors for a bad file.
CadImportOutcome import_cad_product(const CadImportRequest& request);
nlohmann::json to_json(const CadImportOutcome& outcome);

/// Whether this build reads STEP files (cmake -DASMPLAN_WITH_CAD, on by default); without it a
/// STEP path is refused with a UsageError that says so.
inline bool cad_import_available() { return cad_support_built(); }

}  // namespace asmplan
