// SPDX-License-Identifier: Apache-2.0
#include "io/sqlite.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

#include <sys/stat.h>

namespace asmplan {

namespace {

// SQLite opens the database and its side files with a blocking open(2): a FIFO there (or a
// device) would hang the command for ever. What is there must be a regular file, or nothing.
void require_regular_or_absent(const std::string& path, const std::string& database) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return;
    if (S_ISREG(st.st_mode)) return;
    if (path == database)
        throw DatabaseError(fmt::format("{}: is not a database: not a regular file ({})", path,
                                        S_ISDIR(st.st_mode) ? "a folder" : "a FIFO, socket or device"));
    throw DatabaseError(fmt::format("{}: cannot open the database: its side file {} is not a regular file ({})", database, path,
                                    S_ISDIR(st.st_mode) ? "a folder" : "a FIFO, socket or device"));
}

}  // namespace

Database::Database(const std::string& path, Mode mode) : path_(path) {
    // SQLite reads "file:...?options" as a URI (nolock=1 and immutable=1 would switch off its
    // locking) and ":memory:" as a database that vanishes at the end of the command.
    if (path.rfind("file:", 0) == 0 || path == ":memory:" || path.empty())
        throw DatabaseError(
            fmt::format("'{}': a database is a file path; SQLite's URIs and in-memory databases are not taken (for a "
                        "file of that name, put ./ in front of it)",
                        path));
    for (const char* side : {"", "-journal", "-wal", "-shm"}) require_regular_or_absent(path + side, path);
    int flags = mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY
                : mode == Mode::ReadWrite ? SQLITE_OPEN_READWRITE
                                          : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
    flags |= SQLITE_OPEN_NOMUTEX;
    const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
    if (rc != SQLITE_OK) {
        const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
        sqlite3_close(db_);
        db_ = nullptr;
        throw DatabaseError(fmt::format("{}: cannot open database: {}", path, message));
    }
    sqlite3_extended_result_codes(db_, 1);
    // A reader or a second writer waits for a lock rather than failing at once.
    sqlite3_busy_timeout(db_, 10000);
}

Database::~Database() { sqlite3_close_v2(db_); }

void Database::fail(const std::string& what) const {
    const int code = sqlite3_errcode(db_);
    std::string message = sqlite3_errmsg(db_);
    if ((code & 0xff) == SQLITE_NOTADB) message = "the file is not a database (not an SQLite file, or encrypted)";
    if ((code & 0xff) == SQLITE_CORRUPT) message = "the database file is damaged (truncated or corrupt): " + message;
    if ((code & 0xff) == SQLITE_FULL) message = "the disk is full; the change was rolled back, the database is as it was";
    // An I/O error creating or writing a side file (the journal) says only "disk I/O error":
    // the system's reason is the one to give.
    if ((code & 0xff) == SQLITE_IOERR || (code & 0xff) == SQLITE_CANTOPEN) {
        const int system = sqlite3_system_errno(db_);
        if (system == ENOSPC || system == EDQUOT)
            message =
                "the disk is full (its journal could not be written); the change was rolled back, the database is as it was";
        else if (system == EROFS || system == EACCES || system == EPERM)
            message =
                fmt::format("{} (its folder is read-only or not writable: SQLite writes a journal beside the database)", message);
        else if (system != 0) message = fmt::format("{} ({})", message, std::strerror(system));
    }
    if ((code & 0xff) == SQLITE_READONLY) message = "the database is read-only (file permissions or a read-only folder)";
    if (code == SQLITE_CONSTRAINT_CHECK || code == SQLITE_CONSTRAINT_NOTNULL)
        message = "a value breaks a rule of the database schema (" + message + "); asmplan check should have refused it";
    throw DatabaseError(fmt::format("{}: {}: {}", path_, what, message));
}

void Database::exec(const std::string& sql) {
    char* error = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
        sqlite3_free(error);
        fail("database error");
    }
}

Statement Database::prepare(const std::string& sql) { return Statement(*this, sql); }

Statement::Statement(Database& db, const std::string& sql) : db_(&db) {
    if (sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) db.fail("cannot prepare a query");
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement& Statement::bind(int index, std::int64_t value) {
    if (sqlite3_bind_int64(stmt_, index, value) != SQLITE_OK) db_->fail("bind failed");
    return *this;
}
Statement& Statement::bind(int index, double value) {
    if (sqlite3_bind_double(stmt_, index, value) != SQLITE_OK) db_->fail("bind failed");
    return *this;
}
Statement& Statement::bind(int index, const std::string& value) {
    if (sqlite3_bind_text(stmt_, index, value.c_str(), static_cast<int>(value.size()), SQLITE_TRANSIENT) != SQLITE_OK)
        db_->fail("bind failed");
    return *this;
}
Statement& Statement::bind(int index, std::nullopt_t) {
    if (sqlite3_bind_null(stmt_, index) != SQLITE_OK) db_->fail("bind failed");
    return *this;
}

bool Statement::step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    db_->fail("query failed");
}

void Statement::run() {
    while (step()) {
    }
    reset();
}

void Statement::reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
}

std::string Statement::text(int column) const {
    const unsigned char* t = sqlite3_column_text(stmt_, column);
    return t ? std::string(reinterpret_cast<const char*>(t), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)))
             : std::string();
}

Transaction::Transaction(Database& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }

Transaction::~Transaction() {
    if (!done_) sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
    db_.exec("COMMIT");
    done_ = true;
}

}  // namespace asmplan
