// SPDX-License-Identifier: Apache-2.0
// Where the inputs of a plan come from: a product file or a database entry, the resource
// catalogue and the workcell, with the fallbacks a user expects (docs/design.md, "Planning").
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cad/cad_model.hpp"
#include "io/result_json.hpp"
#include "model/product.hpp"
#include "model/resource.hpp"
#include "model/workcell.hpp"

namespace asmplan {

/// A product JSON file, or a database and a product name.
struct ProductSource {
    std::string path;
    std::string db;
    std::string name;
};

/// The source in words, as a report's footer names its input: the file, "the bundled product
/// X", or "product X of the database D".
std::string describe_source(const ProductSource& source);

/// Throws UsageError when the source is incomplete or ambiguous, else the reader's errors. A
/// STEP source's meshes go to `geometry` when it is given (one import serves the product and
/// the report's 3D view).
Product read_product(const ProductSource& source, std::shared_ptr<const CadAssembly>* geometry = nullptr);

/// The catalogue: `path` when given, else the database's described resources, else the bundled
/// data/resources/catalogue.json.
ResourceCatalogue find_catalogue(const ProductSource& source, const std::string& path);

/// The workcell: `path` when given, else the database's layout for the product, else the
/// bundled data/workcells/PRODUCT.json, else for a product imported from a STEP file asmplan's
/// generic cell (data/workcells/generic.json, with its Workcell::notice saying so);
/// std::nullopt when there is none. A cell with a rack area gets its slots laid out for the
/// product (taskplan/rack_layout.hpp).
std::optional<Workcell> find_workcell(const Product& product, const std::string& path, const ProductSource& source = {});

/// As find_workcell, but a missing workcell is a UsageError that says how to give one, and a
/// product the generic cell cannot hold a ValidationError that says why.
Workcell require_workcell(const Product& product, const std::string& path, const ProductSource& source = {});

/// A product document (docs/product-format.md) parsed and validated; `source` names it in
/// errors, `base_dir` resolves the CSV files it names.
Product parse_product_document(const std::string& text, const std::string& source, const std::string& base_dir);
/// The version of the product format this build writes and reads.
int product_document_version();
/// The product as its file holds it, and the file written whole or not at all, never over the
/// file the product was read from.
nlohmann::json product_document(const Product& product);
void write_product(const std::string& path, const Product& product);

/// Throws IoError when `path` is the file `product` was read from (its source). Within one
/// command the InputScope of util/file.hpp protects every input; an object that outlives the
/// call that read it (Python's Product and Plan) keeps its own file safe with this.
void check_not_the_products_file(const std::string& path, const Product& product);
/// Text made from a product (a report), written whole or not at all and never over its file.
void write_product_output(const std::string& path, const std::string& content, const Product& product);

/// A plan file (the JSON of `solve --json` or `plan --json`, or {"sequence": [ids]}).
PlanFile read_plan_file(const std::string& path);
/// A comparison file (the JSON of `compare --json`).
nlohmann::json read_comparison_file(const std::string& path);

}  // namespace asmplan
