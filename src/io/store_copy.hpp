// SPDX-License-Identifier: Apache-2.0
// `db copy`: one store into another, whichever engines keep them (SQLite to PostgreSQL when a
// team starts sharing, and back for a laptop).
#pragma once

#include <cstddef>

#include "io/product_store.hpp"

namespace asmplan {

struct StoreCopyCounts {
    std::size_t products = 0, resources = 0, workcells = 0, plans = 0;
};

/// Copies every resource, product, workcell and saved plan of `from` into `to`, which must be
/// empty (a new store), in one transaction of `to`: all of it or, on an error, nothing. What a
/// store gives back (products, resources in their order, workcells, plans with their ids and
/// times) is the same in the copy, byte for byte.
StoreCopyCounts copy_store(ProductStore& from, ProductStore& to);

}  // namespace asmplan
