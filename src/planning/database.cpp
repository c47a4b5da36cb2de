// SPDX-License-Identifier: Apache-2.0
#include "planning/database.hpp"

#include "io/resource_json.hpp"
#include "io/workcell_json.hpp"
#include "planning/sources.hpp"

namespace asmplan {

void create_database(const std::string& location) { ProductStore::init(location); }

StoreCopyCounts copy_database(const std::string& from, const std::string& to) {
    ProductStore source(from, false);
    ProductStore target(to, true);
    return copy_store(source, target);
}

Product import_product_file(const std::string& db, const std::string& path, const ImportOptions& options) {
    // Checked before the database is opened for writing: an infeasible product is never stored.
    Product product = check_product(read_product(ProductSource{path, {}, {}})).product;
    ProductStore store(db, true);
    store.import_product(product, options);
    return product;
}

Workcell import_workcell_file(const std::string& db, const std::string& product, const std::string& path) {
    Workcell cell = read_workcell_file(path);
    ProductStore store(db, true);
    store.save_workcell(product, cell);
    return cell;
}

std::size_t import_resources_file(const std::string& db, const std::string& path, bool replace) {
    const ResourceCatalogue catalogue = read_catalogue_file(path);
    ProductStore store(db, true);
    store.import_resources(catalogue, replace);
    return catalogue.resources.size();
}

bool has_product(const std::string& db, const std::string& name) { return ProductStore(db, false).has_product(name); }

Product load_stored_product(const std::string& db, const std::string& name) { return ProductStore(db, false).load_product(name); }

std::vector<ProductSummary> list_products(const std::string& db) { return ProductStore(db, false).list_products(); }

nlohmann::json to_json(const std::vector<ProductSummary>& products) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& p : products) list.push_back({{"name", p.name}, {"description", p.description}, {"parts", p.parts}, {"plans", p.plans}});
    return list;
}

std::vector<SavedPlan> list_plans(const std::string& db, const std::string& product) {
    return ProductStore(db, false).list_plans(product);
}

nlohmann::json to_json(const SavedPlan& p) {
    return {{"id", p.id},     {"created", p.created}, {"algorithm", p.algorithm}, {"objective", p.objective},
            {"seed", p.seed}, {"options", p.options}, {"sequence", p.sequence},   {"value", p.value},
            {"status", p.status}, {"metrics", p.metrics}, {"seconds", p.seconds}};
}

nlohmann::json to_json(const std::vector<SavedPlan>& plans) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& p : plans) list.push_back(to_json(p));
    return list;
}

std::int64_t save_plan(const std::string& db, const SavedPlan& plan) { return ProductStore(db, true).save_plan(plan); }

bool delete_plan(const std::string& db, const std::string& product, std::int64_t id) {
    return ProductStore(db, true).delete_plan(product, id);
}

SavedPlan saved_plan(const std::string& product, const PlanResult& plan, nlohmann::json options) {
    options["dialect"] = plan.execution.dialect;
    options["cycle_time_s"] = plan.execution.cycle.total;
    SavedPlan saved = saved_plan(product, plan.problem, plan.solve, std::move(options));
    saved.program = plan.execution.files.front().content;
    return saved;
}

void store_selected_tools(const std::string& db, const std::string& product, const ToolSelection& chosen,
                          const ResourceCatalogue& catalogue) {
    ProductStore store(db, true);
    // The chosen resources must exist in the database with their attributes.
    ResourceCatalogue used;
    for (const auto& selection : chosen.selection.parts)
        for (const auto& c : selection.candidates)
            if (const Resource* r = catalogue.find(c.resource); r && !used.find(r->name)) used.resources.push_back(*r);
    store.import_resources(used, true);
    std::vector<std::vector<std::string>> tools;
    for (const Part& p : chosen.product.parts) tools.push_back(p.tools);
    store.set_part_tools(product, tools);
}

}  // namespace asmplan
