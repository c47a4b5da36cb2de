// SPDX-License-Identifier: Apache-2.0
// The product database (io/product_store.hpp) as the faces use it: create, import, export and
// list products, workcells, resources and saved plans. The command line's `db` commands, the
// `--save` options, the Python module and the server all come through here, so a listing is
// one JSON document wherever it is shown (docs/database.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/product_store.hpp"
#include "io/store_copy.hpp"
#include "planning/planner.hpp"

namespace asmplan {

/// A new empty database: an SQLite file (refuses a path that exists) or, for a
/// `postgresql://` URI, the store's tables in an empty PostgreSQL database or schema.
void create_database(const std::string& location);

/// Every product, resource, workcell and saved plan of one database copied into another, new
/// one, in one transaction (io/store_copy.hpp): SQLite to PostgreSQL and back.
StoreCopyCounts copy_database(const std::string& from, const std::string& to);

/// The product file (JSON, .sop or STEP, planning/sources.hpp) checked feasible and stored.
Product import_product_file(const std::string& db, const std::string& path, const ImportOptions& options);
/// The workcell file stored as the product's layout; returns the cell.
Workcell import_workcell_file(const std::string& db, const std::string& product, const std::string& path);
/// The catalogue file's resources stored; returns how many.
std::size_t import_resources_file(const std::string& db, const std::string& path, bool replace);

bool has_product(const std::string& db, const std::string& name);
Product load_stored_product(const std::string& db, const std::string& name);

std::vector<ProductSummary> list_products(const std::string& db);
nlohmann::json to_json(const std::vector<ProductSummary>& products);

std::vector<SavedPlan> list_plans(const std::string& db, const std::string& product);
nlohmann::json to_json(const SavedPlan& plan);
nlohmann::json to_json(const std::vector<SavedPlan>& plans);

/// Stores a plan; returns its id.
/// Saves a plan and returns its id; a plan identical to a saved one (algorithm, objective,
/// seed, options, sequence, program) is not saved twice: that one's id is returned.
std::int64_t save_plan(const std::string& db, const SavedPlan& plan);
/// Deletes a saved plan of the product; false when it has none of that id.
bool delete_plan(const std::string& db, const std::string& product, std::int64_t id);

/// A finished plan as the database keeps it: the solve with `options`, the dialect, the cycle
/// time and the main program file.
SavedPlan saved_plan(const std::string& product, const PlanResult& plan, nlohmann::json options);

/// The tools the rules chose, stored for the product with the resources they name.
void store_selected_tools(const std::string& db, const std::string& product, const ToolSelection& chosen,
                          const ResourceCatalogue& catalogue);

}  // namespace asmplan
