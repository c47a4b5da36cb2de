// SPDX-License-Identifier: Apache-2.0
// A fresh place for a product store, in either engine: an SQLite file in a test's folder, or a
// new schema on the PostgreSQL server that ASMPLAN_TEST_POSTGRESQL names (a URI whose role may
// create schemas; scripts/postgres-server.sh starts one, make test's postgres stage sets it).
// The store's suite runs on both; without a server the PostgreSQL runs skip, saying why.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <string>

#include "io/database.hpp"
#include "util/hash.hpp"

namespace asmplan::testing {

inline std::string postgresql_server() {
    const char* uri = std::getenv("ASMPLAN_TEST_POSTGRESQL");
    return uri ? uri : "";
}

inline const char* no_postgresql_server =
    "no PostgreSQL server: set ASMPLAN_TEST_POSTGRESQL (scripts/postgres-server.sh start DIR prints it)";

class StoreLocation {
public:
    // `folder` holds the SQLite file; `label` tells two stores of one test apart.
    StoreLocation(Dialect dialect, const std::string& folder, const std::string& label) : dialect_(dialect) {
        if (dialect == Dialect::SQLite) {
            location_ = folder + "/" + label + ".db";
            return;
        }
        // Unique per process and test (a schema name has at most 63 bytes).
        schema_ = "t" + std::to_string(::getpid()) + "_" + hex_digest(fnv1a_64(folder + "/" + label));
        Database admin(postgresql_server(), Database::Mode::ReadWrite);
        admin.exec("DROP SCHEMA IF EXISTS " + schema_ + " CASCADE; CREATE SCHEMA " + schema_);
        const std::string& server = postgresql_server();
        location_ = server + (server.find('?') == std::string::npos ? "?" : "&") + "options=-csearch_path%3D" + schema_;
    }
    ~StoreLocation() {
        if (schema_.empty()) return;
        try {
            Database admin(postgresql_server(), Database::Mode::ReadWrite);
            admin.exec("DROP SCHEMA IF EXISTS " + schema_ + " CASCADE");
        } catch (...) {
            // A server gone at the end of a test leaves its schema behind; the test has failed already.
        }
    }
    StoreLocation(const StoreLocation&) = delete;
    StoreLocation& operator=(const StoreLocation&) = delete;

    const std::string& location() const { return location_; }
    Dialect dialect() const { return dialect_; }

private:
    Dialect dialect_;
    std::string location_;
    std::string schema_;
};

inline std::string dialect_name(Dialect d) { return d == Dialect::PostgreSQL ? "PostgreSQL" : "SQLite"; }

}  // namespace asmplan::testing
