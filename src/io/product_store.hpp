// SPDX-License-Identifier: Apache-2.0
// The product and resource database, the planner's system of record (docs/database.md): an
// SQLite file by default (one file, no server; WAL mode lets a planner read while another
// process imports), or a PostgreSQL server a team shares (io/database.hpp). Every multi-row
// change is one transaction, so a failed import leaves the database as it was, and writers
// take turns, so concurrent ones lose nothing.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/database.hpp"
#include "io/store_schema.hpp"
#include "model/product.hpp"
#include "model/resource.hpp"
#include "model/workcell.hpp"

namespace asmplan {

inline constexpr int store_schema_version = 6;
inline constexpr int store_application_id = 0x41534D50;  // "ASMP"

struct ProductSummary {
    std::string name;
    std::string description;
    int parts = 0;
    int plans = 0;
};

struct SavedPlan {
    std::int64_t id = 0;
    std::string product;
    std::string created;  // ISO 8601, UTC
    std::string algorithm;
    std::string objective;
    std::uint64_t seed = 0;
    nlohmann::json options = nlohmann::json::object();
    std::vector<int> sequence;  // 1-based ids
    double value = 0;
    std::string status;
    nlohmann::json metrics = nlohmann::json::object();
    double seconds = 0;
    std::string program;  // robot program text, when one was written
};

struct ImportOptions {
    bool replace = false;     // replace a product of the same name, keeping its workcell and saved plans
    bool drop_plans = false;  // with replace: delete saved plans that no longer fit (another part count)
    bool add_tools = false;  // register unknown tool names as bare resources
    // Test hook, called after every row written with the count so far: lets a test fail or
    // kill an import halfway and prove that nothing of it remains.
    std::function<void(int)> after_row;
};

class ProductStore {
public:
    // Creates the store with the current schema (or an older one, for migration tests) in a
    // new SQLite file or an empty PostgreSQL database (or schema); refuses one that holds
    // anything.
    static void init(const std::string& path, int version = store_schema_version);
    // Opens an existing asmplan database (migrating an older schema forward when writable).
    ProductStore(const std::string& path, bool writable);

    void import_product(const Product& product, const ImportOptions& options = {});
    void import_resources(const ResourceCatalogue& catalogue, bool replace = false);
    Product load_product(const std::string& name);
    std::vector<ProductSummary> list_products();
    ResourceCatalogue load_resources();
    bool has_product(const std::string& name);
    // Replaces the tool candidates of every part (resource names must exist), in one transaction.
    void set_part_tools(const std::string& product, const std::vector<std::vector<std::string>>& tools);

    // The workcell layout a product is planned in (one per product; replaced on save).
    void save_workcell(const std::string& product, const Workcell& cell);
    std::optional<Workcell> load_workcell(const std::string& product);

    // The saved plans (io/plan_store.cpp): an identical plan is saved once (its id returned).
    std::int64_t save_plan(const SavedPlan& plan);
    std::vector<SavedPlan> list_plans(const std::string& product);
    // False when the product has no plan of that id.
    bool delete_plan(const std::string& product, std::int64_t id);
    // A plan as it was saved elsewhere, with its id and time (io/store_copy.cpp); ids_kept()
    // after the last one makes the next saved plan's id follow them.
    void insert_plan_as_saved(const SavedPlan& plan);
    void ids_kept();

    // True when the store holds no product, resource or plan.
    bool is_empty();
    int schema_version();
    Database& database() { return db_; }

private:
    std::int64_t product_id(const std::string& name);
    void migrate();
    Database db_;
    const StoreSchema& schema_;
};

}  // namespace asmplan
