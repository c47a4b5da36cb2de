// SPDX-License-Identifier: Apache-2.0
#include "io/store_copy.hpp"

#include <fmt/format.h>

namespace asmplan {

StoreCopyCounts copy_store(ProductStore& from, ProductStore& to) {
    Transaction t(to.database());
    if (!to.is_empty())
        throw DatabaseError(
            fmt::format("{}: is not empty; `db copy` writes into a new store only (make one with `asmplan db "
                        "init`), so that nothing in it is merged or replaced",
                        to.database().path()));
    StoreCopyCounts counts;
    // Resources first, in their order: the products' tools refer to them by name.
    const ResourceCatalogue resources = from.load_resources();
    to.import_resources(resources);
    counts.resources = resources.resources.size();
    for (const ProductSummary& summary : from.list_products()) {
        to.import_product(from.load_product(summary.name));
        ++counts.products;
        if (const auto cell = from.load_workcell(summary.name)) {
            to.save_workcell(summary.name, *cell);
            ++counts.workcells;
        }
        for (const SavedPlan& plan : from.list_plans(summary.name)) {
            to.insert_plan_as_saved(plan);
            ++counts.plans;
        }
    }
    to.ids_kept();
    t.commit();
    return counts;
}

}  // namespace asmplan
