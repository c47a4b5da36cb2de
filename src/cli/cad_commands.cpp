// import-cad: a STEP assembly in, an asmplan product file out (docs/cad-import.md).
#include "cli/common.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>

#include "cad/cad_import.hpp"
#include "io/product_json.hpp"
#include "model/errors.hpp"
#include "model/validation.hpp"

namespace asmplan::cli {

namespace {

struct ImportArgs {
    std::string input, out_file, base, subassemblies = "top";
    std::vector<std::string> directions;
    CadImportOptions options;
    bool json = false;
};

int import_cad_command(ImportArgs& a, std::ostream& out) {
    CadImportOptions o = a.options;
    o.base_part = a.base;
    if (!a.directions.empty()) {
        o.directions.clear();
        for (const std::string& text : a.directions) {
            const auto d = parse_direction(text);
            if (!d) throw UsageError(fmt::format("--directions: '{}' is not one of +x -x +y -y +z -z", text));
            if (std::find(o.directions.begin(), o.directions.end(), *d) == o.directions.end()) o.directions.push_back(*d);
        }
    }
    const auto level = parse_subassembly_level(a.subassemblies);
    if (!level) throw UsageError(fmt::format("--subassemblies: '{}' is not top, lowest or none", a.subassemblies));
    o.subassemblies = *level;
    CadImport imported = import_cad(a.input, o);
    require_valid(imported.product);
    write_product_file(a.out_file, imported.product);
    const auto fastening = imported.threaded.size();
    if (a.json) {
        nlohmann::json j = {{"file", a.input},
                            {"out", a.out_file},
                            {"parts", imported.product.size()},
                            {"subassemblies", imported.product.subassemblies.size()},
                            {"fastening_precedences", fastening},
                            {"seconds", {{"read_and_mesh", imported.read_seconds}, {"interference", imported.sweep_seconds},
                                         {"contact", imported.contact_seconds}}}};
        out << j.dump(2) << "\n";
    } else {
        out << fmt::format("{}: {} parts, {} subassemblies from the product tree, {} fastening precedences (nut after its shaft)\n",
                           a.input, imported.product.size(), imported.product.subassemblies.size(), fastening);
        out << fmt::format("read and meshed in {:.2f} s, interference in {:.2f} s, contact in {:.2f} s\n", imported.read_seconds,
                           imported.sweep_seconds, imported.contact_seconds);
        out << fmt::format("wrote {}\n", a.out_file);
    }
    return exit_ok;
}

}  // namespace

void add_import_cad_command(CLI::App& app, CommandTable& table, Context& context) {
    auto a = std::make_shared<ImportArgs>();
    auto* cmd = app.add_subcommand("import-cad", "Derive a product file from a STEP assembly: interference, contact, fastening, attributes");
    cmd->add_option("file", a->input, "the STEP file (AP203, AP214, AP242)")->required();
    cmd->add_option("--out", a->out_file, "the product JSON to write")->required();
    cmd->add_option("--base", a->base, "the base part's name (default: the part of largest volume)");
    cmd->add_option("--tolerance", a->options.tolerance, "mm: surfaces closer than this touch, overlaps smaller than this slide")
        ->capture_default_str();
    cmd->add_option("--density", a->options.default_density, "kg/mm^3 for parts without a material in the file (7.85e-6: steel)")
        ->capture_default_str();
    cmd->add_option("--directions", a->directions, "assembly directions to derive (default: all six)")->delimiter(',');
    cmd->add_option("--subassemblies", a->subassemblies, "from the product tree: top (its first level), lowest, or none")
        ->capture_default_str();
    cmd->add_option("--threads", a->options.threads, "threads for the geometry (0: every core); the result does not depend on it")
        ->check(CLI::Range(0, 256))
        ->capture_default_str();
    cmd->add_flag("--json", a->json, "machine-readable summary");
    cmd->footer("plan, solve, check and report take a STEP file directly, with these defaults (docs/cad-import.md).\n"
                "Example: asmplan import-cad assembly.step --out assembly.json");
    table.add(cmd, [a, &context] { return import_cad_command(*a, context.out); });
}

}  // namespace asmplan::cli
