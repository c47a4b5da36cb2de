// SPDX-License-Identifier: Apache-2.0
// The engines behind io/database.hpp, each in its own file: io/sqlite.cpp and
// io/postgresql.cpp (built with libpq, ASMPLAN_WITH_POSTGRESQL; without it
// io/postgresql_unavailable.cpp says so).
#pragma once

#include <memory>
#include <string>

#include "io/database.hpp"

namespace asmplan {

std::unique_ptr<DatabaseBackend> open_sqlite(const std::string& path, Database::Mode mode);
std::unique_ptr<DatabaseBackend> open_postgresql(const std::string& uri, Database::Mode mode);

}  // namespace asmplan
