// SPDX-License-Identifier: Apache-2.0
// import-cad: a STEP assembly in, an asmplan product file out (docs/cad-import.md).
#include "cli/common.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>

#include "planning/cad_import.hpp"
#include "util/errors.hpp"

namespace asmplan::cli {

namespace {

struct ImportArgs {
    CadImportRequest request;
    std::string out_file;
    bool json = false;
};

int import_cad_command(const ImportArgs& a, std::ostream& out) {
    const CadImportOutcome imported = import_cad_product(a.request);
    write_product(a.out_file, imported.product);
    if (a.json) {
        nlohmann::json j = to_json(imported);
        j["out"] = a.out_file;
        out << j.dump(2) << "\n";
    } else {
        out << fmt::format(
            "{}: {} parts, {} subassemblies from the product tree, {} fastening precedences (a nut after its shaft, a screw "
            "after the part it is in)\n",
            imported.file, imported.product.size(), imported.product.subassemblies.size(), imported.fastening_precedences);
        const SkippedGeometry& s = imported.skipped;
        if (s.empty_solids + s.open_faces + s.free_curves + s.free_points + s.reference_leaves + s.surface_leaves > 0)
            out << fmt::format(
                "skipped as reference geometry: {} open faces, {} free curves, {} free points, {} solids of no volume, {} "
                "leaves with no face, {} bodies of surfaces beside a solid\n",
                s.open_faces, s.free_curves, s.free_points, s.empty_solids, s.reference_leaves, s.surface_leaves);
        if (s.sewn_solids > 0) out << fmt::format("made solid from closed shells or sewn faces: {}\n", s.sewn_solids);
        if (s.coarse_faces > 0)
            out << fmt::format("faces meshed only in a coarser pass (10 or 100 times the deflection): {}\n", s.coarse_faces);
        out << fmt::format("length unit: {}\n", imported.length_unit);
        if (!imported.overlaps.empty())
            out << fmt::format("parts that overlap in the assembled state: {}\n", imported.overlaps.size());
        for (const nlohmann::json& o : imported.overlaps)
            out << fmt::format("  '{}' and '{}': {}, {:.3f} mm^3; {}\n", o["parts"][0].get<std::string>(),
                               o["parts"][1].get<std::string>(), o["class"].get<std::string>(), o["volume_mm3"].get<double>(),
                               o["decided"].get<std::string>());
        for (const std::string& w : imported.warnings) out << fmt::format("warning: {}\n", w);
        out << fmt::format("read and meshed in {:.2f} s, interference in {:.2f} s, overlaps in {:.2f} s, contact in {:.2f} s\n",
                           imported.read_seconds, imported.sweep_seconds, imported.overlap_seconds, imported.contact_seconds);
        out << fmt::format("wrote {}\n", a.out_file);
    }
    return exit_ok;
}

}  // namespace

void add_import_cad_command(CLI::App& app, CommandTable& table, Context& context) {
    auto a = std::make_shared<ImportArgs>();
    auto* cmd = app.add_subcommand("import-cad", "Derive a product file from a STEP assembly: interference, contact, fastening, attributes");
    CadImportRequest& r = a->request;
    cmd->add_option("file", r.path, "the STEP file (AP203, AP214, AP242)")->required();
    cmd->add_option("--out,-o", a->out_file, "the product JSON to write")->required();
    cmd->add_option("--base", r.options.base_part, "the base part's name (default: the part of largest volume)");
    cmd->add_option("--tolerance", r.options.tolerance, "mm: surfaces closer than this touch, overlaps smaller than this slide")
        ->capture_default_str();
    cmd->add_option("--density", r.options.default_density, "kg/mm^3 for parts without a material in the file (7.85e-6: steel)")
        ->capture_default_str();
    cmd->add_option("--unit", r.unit,
                    "read the file's values in this unit instead of the one it declares: mm, cm, m, in, ft, um");
    cmd->add_option("--up", r.up, "the file's axis that points up (+x -x +y -y +z -z), turned onto +z")->capture_default_str();
    cmd->add_option("--overlap-tolerance", r.options.overlap_tolerance,
                    "mm: parts overlapping in the assembled state by no more are taken as touching")
        ->capture_default_str();
    cmd->add_option("--codepage", r.codepage, "the code page of names the file writes as raw 8-bit bytes (cp1251, cp1252, ...)")
        ->capture_default_str();
    cmd->add_option("--directions", r.directions, "assembly directions to derive (default: all six)")->delimiter(',');
    cmd->add_option("--subassemblies", r.subassemblies, "from the product tree: top (its first level), lowest, or none")
        ->capture_default_str();
    cmd->add_option("--threads", r.options.threads, "threads for the geometry (0: every core); the result does not depend on it")
        ->check(CLI::Range(0, 256))
        ->capture_default_str();
    cmd->add_flag("--json", a->json, "machine-readable summary");
    cmd->footer("plan, solve, check and report take a STEP file directly, with these defaults (docs/cad-import.md).\n"
                "Example: asmplan import-cad assembly.step --out assembly.json");
    table.add(cmd, [a, &context] { return import_cad_command(*a, context.out); });
}

}  // namespace asmplan::cli
