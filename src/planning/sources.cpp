// SPDX-License-Identifier: Apache-2.0
#include "planning/sources.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>

#include "cad/cad_import.hpp"
#include "io/product_json.hpp"
#include "util/file.hpp"
#include "io/product_store.hpp"
#include "io/resource_json.hpp"
#include "io/sop.hpp"
#include "io/workcell_json.hpp"
#include "util/errors.hpp"
#include "model/validation.hpp"
#include "util/data_paths.hpp"
#include "util/suggest.hpp"
#include "planning/listings.hpp"
#include "taskplan/rack_layout.hpp"

namespace asmplan {

namespace {

// A bare word that names no file is a bundled case study: `plan punching_machine` reads
// data/products/punching_machine.json. A word that names neither is refused with the nearest
// bundled name.
std::string bundled_or_file(const std::string& path) {
    namespace fs = std::filesystem;
    const fs::path given(path);
    std::error_code ec;
    if (fs::exists(given, ec) || given.has_parent_path() || given.has_extension()) return path;
    const fs::path folder = fs::path(default_data_dir()) / "products";
    const fs::path bundled = folder / (path + ".json");
    if (fs::is_regular_file(bundled, ec)) return bundled.string();
    const std::vector<std::string> names = bundled_product_names();
    throw IoError(fmt::format("{}: no such file, and no bundled product of that name{} (bundled products: {})", path,
                              did_you_mean(path, names), names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "))));
}

}  // namespace

std::string describe_source(const ProductSource& source) {
    if (!source.name.empty()) return fmt::format("product '{}' of the database {}", source.name, source.db);
    if (source.path.empty()) return "";
    std::error_code ec;
    const std::filesystem::path given(source.path);
    if (!std::filesystem::exists(given, ec) && !given.has_parent_path() && !given.has_extension())
        return fmt::format("the bundled product {}", source.path);
    return source.path;
}

Product read_product(const ProductSource& source, std::shared_ptr<const CadAssembly>* geometry) {
    const bool from_db = !source.db.empty() || !source.name.empty();
    if (from_db && !source.path.empty())
        throw RequestError(FieldMessage({"give either ", FieldName{"path"}, " or ", FieldName{"db"}, " with ", FieldName{"name"}, ", not both"}));
    if (from_db) {
        if (source.db.empty() || source.name.empty()) throw RequestError(FieldMessage({FieldName{"db"}, " and ", FieldName{"name"}, " go together"}));
        ProductStore store(source.db, false);
        return store.load_product(source.name);
    }
    if (source.path.empty()) throw RequestError(FieldMessage({"no product given: give ", FieldName{"path"}, ", or ", FieldName{"db"}, " with ", FieldName{"name"}}));
    // A TSPLIB sequential ordering problem reads as a product too (io/sop.hpp).
    if (std::filesystem::path(source.path).extension() == ".sop") {
        Product p = read_sop_file(source.path);
        require_valid(p);
        return p;
    }
    // A STEP assembly is imported with the default options (cad/cad_import.hpp).
    if (is_step_path(source.path)) {
        CadImport imported = import_cad(source.path);
        require_valid(imported.product);
        if (geometry) *geometry = std::make_shared<const CadAssembly>(std::move(imported.assembly));
        return std::move(imported.product);
    }
    return read_product_file(bundled_or_file(source.path));
}

ResourceCatalogue find_catalogue(const ProductSource& source, const std::string& path) {
    if (!path.empty()) return read_catalogue_file(path);
    if (!source.db.empty()) {
        ProductStore store(source.db, false);
        ResourceCatalogue c = store.load_resources();
        // Bare resources (names only, from --add-tools) carry nothing the rules can match.
        std::erase_if(c.resources, [](const Resource& r) { return r.type.empty(); });
        if (!c.resources.empty()) return c;
    }
    return read_catalogue_file(default_data_dir() + "/resources/catalogue.json");
}

namespace {

// A product imported from a STEP file plans in asmplan's generic cell when no cell is given
// (data/workcells/generic.json: its rack slots laid out for the parts' sizes); any other product
// needs its own.
bool plans_in_the_generic_cell(const Product& product) {
    return product.provenance.is_object() && product.provenance.value("derived_by", "") == "asmplan import-cad";
}

Workcell generic_workcell(const Product& product) {
    Workcell cell = with_rack_laid_out(read_workcell_file(default_data_dir() + "/workcells/generic.json"), product);
    cell.notice = fmt::format(
        "no workcell given for '{}': planned in asmplan's generic cell ({}), its rack slots laid out for the parts' sizes; "
        "give your own with the workcell option (docs/workcell.md)",
        product.name, cell.source);
    return cell;
}

}  // namespace

std::optional<Workcell> find_workcell(const Product& product, const std::string& path, const ProductSource& source) {
    if (!path.empty()) return with_rack_laid_out(read_workcell_file(path), product);
    if (!source.db.empty()) {
        ProductStore store(source.db, false);
        if (auto cell = store.load_workcell(source.name)) return with_rack_laid_out(*cell, product);
    }
    const std::string bundled = default_data_dir() + "/workcells/" + product.name + ".json";
    if (std::filesystem::exists(bundled)) return with_rack_laid_out(read_workcell_file(bundled), product);
    if (!plans_in_the_generic_cell(product)) return std::nullopt;
    // Where a cell is only wanted (a cycle time), a product too large for the generic cell has none.
    try {
        return generic_workcell(product);
    } catch (const ValidationError&) {
        return std::nullopt;
    }
}

Workcell require_workcell(const Product& product, const std::string& path, const ProductSource& source) {
    if (auto cell = find_workcell(product, path, source)) return *cell;
    if (plans_in_the_generic_cell(product)) return generic_workcell(product);
    throw RequestError(FieldMessage({fmt::format("no workcell for product '{}': give ", product.name), FieldName{"workcell"}, " (docs/workcell.md)"}));
}

Product parse_product_document(const std::string& text, const std::string& source, const std::string& base_dir) {
    return parse_product(text, source, base_dir);
}

int product_document_version() { return product_format_version; }

nlohmann::json product_document(const Product& product) { return product_to_json(product); }

void check_not_the_products_file(const std::string& path, const Product& product) {
    if (product.source.empty()) return;
    std::error_code error;
    if (std::filesystem::equivalent(path, product.source, error))
        throw IoError(fmt::format("{}: is the file product '{}' was read from; refusing to write over it", path, product.name));
}

void write_product(const std::string& path, const Product& product) {
    check_not_the_products_file(path, product);
    write_product_file(path, product);
}

void write_product_output(const std::string& path, const std::string& content, const Product& product) {
    check_not_the_products_file(path, product);
    write_text_file_atomic(path, content);
}

PlanFile read_plan_file(const std::string& path) { return parse_plan_file(read_text_file(path), path); }

nlohmann::json read_comparison_file(const std::string& path) { return parse_comparison(read_text_file(path), path); }

}  // namespace asmplan
