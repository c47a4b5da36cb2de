// SPDX-License-Identifier: Apache-2.0
// What the product store (io/product_store.hpp) needs from each engine beyond the SQL they
// share: the schema in the engine's own types (the same tables, columns, keys and rules;
// io/store_schema_sqlite.cpp, io/store_schema_postgresql.cpp) and where the schema version is
// kept. Both engines have the same list of migrations, version by version.
#pragma once

#include <string>
#include <vector>

#include "io/database.hpp"

namespace asmplan {

class StoreSchema {
public:
    virtual ~StoreSchema() = default;
    /// migrations()[k] takes schema version k to k + 1. Never edit a released step; add one.
    virtual const std::vector<const char*>& migrations() const = 0;
    /// Before `db init` opens the location: refuses one that holds something already.
    virtual void before_create(const std::string& location) const = 0;
    /// `db init`, before its transaction: what the engine sets once for a new database.
    virtual void prepare_new(Database& db) const = 0;
    /// `db init`, inside its transaction, before the migrations: refuses a database that holds
    /// tables already, and makes the record of the version.
    virtual void start_new(Database& db) const = 0;
    /// Before a store is opened: refuses a location that holds none.
    virtual void before_open(const std::string& location) const = 0;
    /// The schema version; refuses a database that is not an asmplan store.
    virtual int version(Database& db) const = 0;
    virtual void set_version(Database& db, int version) const = 0;
    /// After the version is known, before anything is changed: refuses a damaged database.
    virtual void after_open(Database& db) const = 0;
    /// Around the migrations' transaction (SQLite rebuilds tables others refer to).
    virtual void begin_migration(Database& db) const = 0;
    /// Inside the migrations' transaction, after them: refuses a broken reference.
    virtual void check_references(Database& db) const = 0;
    virtual void end_migration(Database& db) const = 0;
    /// After rows were written with their own ids (db copy): the next id follows them.
    virtual void after_explicit_ids(Database& db, const std::string& table) const = 0;
};

const StoreSchema& store_schema(Dialect dialect);
const StoreSchema& sqlite_store_schema();
const StoreSchema& postgresql_store_schema();

}  // namespace asmplan
