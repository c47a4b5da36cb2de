// Where the inputs of a plan come from: a product file or a database entry, the resource
// catalogue and the workcell, with the fallbacks a user expects (docs/design.md, "Planning").
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "cad/cad_model.hpp"
#include "model/product.hpp"
#include "model/resource.hpp"
#include "model/workcell.hpp"

namespace asmplan {

// A product JSON file, or a database and a product name.
struct ProductSource {
    std::string path;
    std::string db;
    std::string name;
};

// Throws UsageError when the source is incomplete or ambiguous, else the reader's errors. A
// STEP source's meshes go to `geometry` when it is given (one import serves the product and
// the report's 3D view).
Product read_product(const ProductSource& source, std::shared_ptr<const CadAssembly>* geometry = nullptr);

// The catalogue: `path` when given, else the database's described resources, else the bundled
// data/resources/catalogue.json.
ResourceCatalogue find_catalogue(const ProductSource& source, const std::string& path);

// The workcell: `path` when given, else the database's layout for the product, else the
// bundled data/workcells/PRODUCT.json; std::nullopt when there is none.
std::optional<Workcell> find_workcell(const Product& product, const std::string& path, const ProductSource& source = {});

// As find_workcell, but a missing workcell is a UsageError that says how to give one.
Workcell require_workcell(const Product& product, const std::string& path, const ProductSource& source = {});

}  // namespace asmplan
