// SPDX-License-Identifier: Apache-2.0
// The store's schema in SQLite (io/store_schema.hpp): the version in PRAGMA user_version, the
// file marked as asmplan's by PRAGMA application_id, JSON columns checked by json_valid.
#include <fmt/format.h>

#include <filesystem>

#include "io/product_store.hpp"
#include "io/store_schema.hpp"
#include "util/file.hpp"

namespace asmplan {

namespace {

// Forward migrations: migrations[k] takes schema version k to k + 1. Never edit a released
// step; add a new one.
const std::vector<const char*> sqlite_migrations{
    // 0 -> 1: products, parts, relations, resources.
    R"sql(
CREATE TABLE products (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE CHECK (length(name) > 0),
  description TEXT NOT NULL DEFAULT '',
  provenance TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(provenance))
);
CREATE TABLE parts (
  product_id INTEGER NOT NULL REFERENCES products(id) ON DELETE CASCADE,
  part_no INTEGER NOT NULL CHECK (part_no >= 1),
  name TEXT NOT NULL,
  type TEXT NOT NULL CHECK (type IN ('functional', 'fastener')),
  count INTEGER NOT NULL CHECK (count >= 1),
  base INTEGER NOT NULL CHECK (base IN (0, 1)),
  operation TEXT NOT NULL,
  mass REAL CHECK (mass IS NULL OR mass >= 0),
  shape TEXT,
  length REAL CHECK (length IS NULL OR length >= 0),
  breadth REAL CHECK (breadth IS NULL OR breadth >= 0),
  height REAL CHECK (height IS NULL OR height >= 0),
  diameter REAL CHECK (diameter IS NULL OR diameter >= 0),
  fastener_type TEXT,
  specification TEXT,
  head_type TEXT,
  head_size_1 REAL CHECK (head_size_1 IS NULL OR head_size_1 >= 0),
  head_size_2 REAL CHECK (head_size_2 IS NULL OR head_size_2 >= 0),
  PRIMARY KEY (product_id, part_no)
);
CREATE TABLE part_directions (
  product_id INTEGER NOT NULL,
  part_no INTEGER NOT NULL,
  rank INTEGER NOT NULL,
  direction TEXT NOT NULL CHECK (direction IN ('+x', '-x', '+y', '-y', '+z', '-z')),
  PRIMARY KEY (product_id, part_no, direction),
  FOREIGN KEY (product_id, part_no) REFERENCES parts(product_id, part_no) ON DELETE CASCADE
);
CREATE TABLE resources (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE CHECK (length(name) > 0),
  kind TEXT NOT NULL CHECK (kind IN ('gripper', 'tool')),
  type TEXT NOT NULL DEFAULT '',
  max_opening REAL CHECK (max_opening IS NULL OR max_opening >= 0),
  gripping_force REAL CHECK (gripping_force IS NULL OR gripping_force >= 0),
  fingers INTEGER CHECK (fingers IS NULL OR fingers >= 1),
  tip_type TEXT,
  shape TEXT,
  size_1 REAL,
  size_2 REAL,
  actuation TEXT,
  assembly_type TEXT,
  preference INTEGER
);
CREATE TABLE part_tools (
  product_id INTEGER NOT NULL,
  part_no INTEGER NOT NULL,
  rank INTEGER NOT NULL,
  resource_id INTEGER NOT NULL REFERENCES resources(id) ON DELETE RESTRICT,
  PRIMARY KEY (product_id, part_no, resource_id),
  FOREIGN KEY (product_id, part_no) REFERENCES parts(product_id, part_no) ON DELETE CASCADE
);
CREATE TABLE matrices (
  product_id INTEGER NOT NULL REFERENCES products(id) ON DELETE CASCADE,
  kind TEXT NOT NULL CHECK (kind IN ('precedence', 'stability', 'contact', 'interference', 'transition')),
  direction TEXT NOT NULL DEFAULT '' CHECK (direction IN ('', '+x', '-x', '+y', '-y', '+z', '-z')),
  PRIMARY KEY (product_id, kind, direction)
);
CREATE TABLE relations (
  product_id INTEGER NOT NULL,
  kind TEXT NOT NULL,
  direction TEXT NOT NULL DEFAULT '',
  i INTEGER NOT NULL CHECK (i >= 1),
  j INTEGER NOT NULL CHECK (j >= 1),
  value REAL NOT NULL,
  PRIMARY KEY (product_id, kind, direction, i, j),
  FOREIGN KEY (product_id, kind, direction) REFERENCES matrices(product_id, kind, direction) ON DELETE CASCADE,
  FOREIGN KEY (product_id, i) REFERENCES parts(product_id, part_no) ON DELETE CASCADE,
  FOREIGN KEY (product_id, j) REFERENCES parts(product_id, part_no) ON DELETE CASCADE
);
CREATE TABLE subassemblies (
  product_id INTEGER NOT NULL REFERENCES products(id) ON DELETE CASCADE,
  sub_no INTEGER NOT NULL,
  name TEXT NOT NULL,
  PRIMARY KEY (product_id, sub_no)
);
CREATE TABLE subassembly_parts (
  product_id INTEGER NOT NULL,
  sub_no INTEGER NOT NULL,
  rank INTEGER NOT NULL,
  part_no INTEGER NOT NULL,
  PRIMARY KEY (product_id, sub_no, part_no),
  FOREIGN KEY (product_id, sub_no) REFERENCES subassemblies(product_id, sub_no) ON DELETE CASCADE,
  FOREIGN KEY (product_id, part_no) REFERENCES parts(product_id, part_no) ON DELETE CASCADE
);
CREATE INDEX part_tools_by_resource ON part_tools(resource_id);
)sql",
    // 1 -> 2: saved plans.
    R"sql(
CREATE TABLE plans (
  id INTEGER PRIMARY KEY,
  product_id INTEGER NOT NULL REFERENCES products(id) ON DELETE CASCADE,
  created TEXT NOT NULL,
  algorithm TEXT NOT NULL,
  objective TEXT NOT NULL,
  seed INTEGER NOT NULL,
  options TEXT NOT NULL CHECK (json_valid(options)),
  sequence TEXT NOT NULL CHECK (json_valid(sequence)),
  value REAL NOT NULL,
  status TEXT NOT NULL,
  metrics TEXT NOT NULL CHECK (json_valid(metrics)),
  seconds REAL NOT NULL,
  program TEXT NOT NULL DEFAULT ''
);
CREATE INDEX plans_by_product ON plans(product_id);
)sql",
    // 2 -> 3: workcell layouts.
    R"sql(
CREATE TABLE workcells (
  product_id INTEGER PRIMARY KEY REFERENCES products(id) ON DELETE CASCADE,
  name TEXT NOT NULL,
  layout TEXT NOT NULL CHECK (json_valid(layout))
);
)sql",
    // 3 -> 4: enclosed-shell products (Song et al. 2014): the shell model and the subassembly kinds.
    R"sql(
CREATE TABLE shells (
  product_id INTEGER PRIMARY KEY REFERENCES products(id) ON DELETE CASCADE,
  model TEXT NOT NULL CHECK (json_valid(model))
);
ALTER TABLE subassemblies ADD COLUMN kind TEXT NOT NULL DEFAULT '' CHECK (kind IN ('', 'axial', 'radial'));
)sql",
    // 4 -> 5: vacuum grippers: no fingers, a cup diameter. SQLite changes a CHECK only by
    // rebuilding the table (migrate() turns foreign keys off around it, as SQLite advises).
    R"sql(
CREATE TABLE resources_v5 (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE CHECK (length(name) > 0),
  kind TEXT NOT NULL CHECK (kind IN ('gripper', 'tool')),
  type TEXT NOT NULL DEFAULT '',
  max_opening REAL CHECK (max_opening IS NULL OR max_opening >= 0),
  gripping_force REAL CHECK (gripping_force IS NULL OR gripping_force >= 0),
  fingers INTEGER CHECK (fingers IS NULL OR fingers >= 0),
  tip_type TEXT,
  shape TEXT,
  size_1 REAL,
  size_2 REAL,
  actuation TEXT,
  assembly_type TEXT,
  preference INTEGER,
  cup_diameter REAL CHECK (cup_diameter IS NULL OR cup_diameter > 0)
);
INSERT INTO resources_v5 (id, name, kind, type, max_opening, gripping_force, fingers, tip_type, shape, size_1, size_2,
                          actuation, assembly_type, preference)
  SELECT id, name, kind, type, max_opening, gripping_force, fingers, tip_type, shape, size_1, size_2, actuation,
         assembly_type, preference FROM resources;
DROP TABLE resources;
ALTER TABLE resources_v5 RENAME TO resources;
)sql",
    // 5 -> 6: where each item of a part is mounted (the assembly frame, mm).
    R"sql(
CREATE TABLE IF NOT EXISTS part_mounting (
  product_id INTEGER NOT NULL,
  part_no INTEGER NOT NULL,
  item INTEGER NOT NULL CHECK (item >= 1),
  x REAL NOT NULL,
  y REAL NOT NULL,
  z REAL NOT NULL,
  PRIMARY KEY (product_id, part_no, item),
  FOREIGN KEY (product_id, part_no) REFERENCES parts(product_id, part_no) ON DELETE CASCADE
);
)sql",
};

int pragma_int(Database& db, const std::string& pragma) {
    Statement s = db.prepare("PRAGMA " + pragma);
    return s.step() ? static_cast<int>(s.integer(0)) : 0;
}

class SqliteStoreSchema final : public StoreSchema {
public:
    const std::vector<const char*>& migrations() const override { return sqlite_migrations; }
    void before_create(const std::string& path) const override {
        std::error_code ec;
        if (std::filesystem::exists(path, ec) && std::filesystem::file_size(path, ec) > 0)
            throw DatabaseError(
                fmt::format("{}: already exists; `db init` creates a new database and never overwrites a file", path));
    }
    void prepare_new(Database& db) const override {
        // WAL: a planner reading the database never blocks an import, nor the other way round.
        db.exec("PRAGMA journal_mode = WAL");
        db.exec(fmt::format("PRAGMA application_id = {}", store_application_id));
    }
    // The file was empty (before_create), and the pragmas keep the version.
    void start_new(Database&) const override {}
    void before_open(const std::string& path) const override {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec))
            throw DatabaseError(fmt::format("{}: no such database (create it with `asmplan db init {}`)", path, path));
        note_input(path);
    }
    int version(Database& db) const override {
        // The file is identified before anything in it is changed.
        const int app = pragma_int(db, "application_id");
        if (app != store_application_id)
            throw DatabaseError(
                fmt::format("{}: is an SQLite database but not an asmplan database (application id {:#x})", db.path(), app));
        return pragma_int(db, "user_version");
    }
    void set_version(Database& db, int version) const override { db.exec(fmt::format("PRAGMA user_version = {}", version)); }
    void after_open(Database& db) const override {
        {
            // Finalised before a migration: an open statement would lock the tables it rebuilds.
            Statement check = db.prepare("PRAGMA quick_check");
            if (!check.step() || check.text(0) != "ok")
                throw DatabaseError(fmt::format("{}: the database file is damaged: {}", db.path(), check.text(0)));
        }
        db.exec("PRAGMA foreign_keys = ON");
    }
    // A table rebuild drops a table others refer to; the references are checked once after.
    void begin_migration(Database& db) const override { db.exec("PRAGMA foreign_keys = OFF"); }
    void check_references(Database& db) const override {
        Statement broken = db.prepare("PRAGMA foreign_key_check");
        if (broken.step())
            throw DatabaseError(fmt::format("{}: migration left a broken reference in table {}", db.path(), broken.text(0)));
    }
    void end_migration(Database& db) const override { db.exec("PRAGMA foreign_keys = ON"); }
    // An INTEGER PRIMARY KEY's next id is always one past the largest.
    void after_explicit_ids(Database&, const std::string&) const override {}
};

}  // namespace

const StoreSchema& sqlite_store_schema() {
    static const SqliteStoreSchema schema;
    return schema;
}

const StoreSchema& store_schema(Dialect dialect) {
    return dialect == Dialect::PostgreSQL ? postgresql_store_schema() : sqlite_store_schema();
}

}  // namespace asmplan
