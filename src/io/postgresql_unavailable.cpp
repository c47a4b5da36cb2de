// SPDX-License-Identifier: Apache-2.0
// A build without libpq (ASMPLAN_WITH_POSTGRESQL=OFF): a postgresql:// location is refused,
// saying why, and SQLite files work as ever.
#include <fmt/format.h>

#include "io/database_engines.hpp"

namespace asmplan {

std::unique_ptr<DatabaseBackend> open_postgresql(const std::string& uri, Database::Mode) {
    throw DatabaseError(
        fmt::format("'{}...': this asmplan was built without PostgreSQL (libpq); rebuild it with "
                    "ASMPLAN_WITH_POSTGRESQL=ON, or use an SQLite file",
                    uri.substr(0, uri.find("://") + 3)));
}

}  // namespace asmplan
