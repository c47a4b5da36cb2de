// SPDX-License-Identifier: Apache-2.0
#include "io/database.hpp"

#include <array>
#include <string_view>

#include "io/database_engines.hpp"

namespace asmplan {

namespace {

using Opener = std::unique_ptr<DatabaseBackend> (*)(const std::string&, Database::Mode);

struct Engine {
    std::string_view scheme;
    Opener open;
};

// The engines by the location's scheme (libpq takes both spellings); a location with none of
// them is an SQLite file path.
const std::array<Engine, 2> engines{{
    {"postgresql://", open_postgresql},
    {"postgres://", open_postgresql},
}};

}  // namespace

bool is_postgresql_location(const std::string& location) {
    for (const Engine& e : engines)
        if (location.rfind(e.scheme, 0) == 0) return true;
    return false;
}

Database::Database(const std::string& location, Mode mode) {
    for (const Engine& e : engines)
        if (location.rfind(e.scheme, 0) == 0) {
            backend_ = e.open(location, mode);
            return;
        }
    backend_ = open_sqlite(location, mode);
}

Database::~Database() = default;
Database::Database(Database&&) noexcept = default;
Database& Database::operator=(Database&&) noexcept = default;

void Database::exec(const std::string& sql) { backend_->exec(sql); }

Statement Database::prepare(const std::string& sql) { return Statement(backend_->prepare(sql)); }

std::int64_t Statement::insert_returning_id() {
    if (!step()) throw DatabaseError("an INSERT ... RETURNING gave no row");
    const std::int64_t id = integer(0);
    run();
    return id;
}

Transaction::Transaction(Database& db, Kind kind) : db_(db), outermost_(db.transaction_depth_ == 0) {
    if (outermost_) {
        if (kind == Kind::Write) db_.backend_->begin_write();
        else db_.backend_->begin_read();
    }
    ++db_.transaction_depth_;
}

Transaction::~Transaction() {
    --db_.transaction_depth_;
    if (outermost_ && !done_) db_.backend_->rollback();
}

void Transaction::commit() {
    if (outermost_) db_.backend_->commit();
    done_ = true;
}

}  // namespace asmplan
