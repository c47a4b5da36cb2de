// SPDX-License-Identifier: Apache-2.0
#include "planning/cad_import.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "io/product_json.hpp"
#include "model/validation.hpp"
#include "util/errors.hpp"

namespace asmplan {

CadImportOutcome import_cad_product(const CadImportRequest& request) {
    CadImportOptions options = request.options;
    if (!request.directions.empty()) {
        options.directions.clear();
        for (const std::string& text : request.directions) {
            const auto d = parse_direction(text);
            if (!d) throw RequestError("directions", fmt::format("'{}' is not one of +x -x +y -y +z -z", text));
            if (std::find(options.directions.begin(), options.directions.end(), *d) == options.directions.end())
                options.directions.push_back(*d);
        }
    }
    const auto level = parse_subassembly_level(request.subassemblies);
    if (!level) throw RequestError("subassemblies", fmt::format("'{}' is not top, lowest or none", request.subassemblies));
    options.subassemblies = *level;
    if (!request.unit.empty()) {
        options.mesh.length_unit_mm = parse_length_unit(request.unit);
        if (!options.mesh.length_unit_mm)
            throw RequestError("unit", fmt::format("'{}' is not one of mm, cm, m, in, inch, ft, um", request.unit));
    }
    const auto up = parse_direction(request.up);
    if (!up) throw RequestError("up", fmt::format("'{}' is not one of +x -x +y -y +z -z", request.up));
    options.mesh.up = *up;
    const auto& codepages = step_codepages();
    if (std::find(codepages.begin(), codepages.end(), request.codepage) == codepages.end())
        throw RequestError("codepage", fmt::format("'{}' is not one of {}", request.codepage, fmt::join(codepages, ", ")));
    options.mesh.codepage = request.codepage;
    CadImport imported = import_cad(request.path, options);
    require_valid(imported.product);
    // What `check` would do with the file import-cad writes: a product it would refuse is the
    // importer's fault, said here and never written.
    try {
        parse_product(product_to_json(imported.product).dump(), request.path);
    } catch (const InputError& e) {
        throw ValidationError(
            fmt::format("{}: the imported product would not read back ({}); please report this", request.path, e.what()));
    }
    CadImportOutcome out;
    out.file = request.path;
    out.fastening_precedences = imported.fastening_precedences;
    out.overlaps = imported.product.provenance.value("overlaps", nlohmann::json::array());
    out.skipped = imported.assembly.skipped;
    out.read_seconds = imported.read_seconds;
    out.sweep_seconds = imported.sweep_seconds;
    out.overlap_seconds = imported.overlap_seconds;
    out.contact_seconds = imported.contact_seconds;
    out.length_unit = imported.product.provenance.value("length_unit", "");
    out.warnings = imported.warnings;
    out.product = std::move(imported.product);
    return out;
}

nlohmann::json to_json(const CadImportOutcome& o) {
    return {{"file", o.file},
            {"parts", o.product.size()},
            {"subassemblies", o.product.subassemblies.size()},
            {"fastening_precedences", o.fastening_precedences},
            {"skipped",
             {{"empty_solids", o.skipped.empty_solids},
              {"open_faces", o.skipped.open_faces},
              {"free_curves", o.skipped.free_curves},
              {"free_points", o.skipped.free_points},
              {"reference_leaves", o.skipped.reference_leaves},
              {"surface_leaves", o.skipped.surface_leaves}}},
            {"sewn_solids", o.skipped.sewn_solids},
            {"coarsely_meshed_faces", o.skipped.coarse_faces},
            {"length_unit", o.length_unit},
            {"warnings", o.warnings},
            {"overlaps", o.overlaps},
            {"seconds",
             {{"read_and_mesh", o.read_seconds},
              {"interference", o.sweep_seconds},
              {"overlaps", o.overlap_seconds},
              {"contact", o.contact_seconds}}}};
}

}  // namespace asmplan
