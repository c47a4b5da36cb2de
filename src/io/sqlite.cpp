// SPDX-License-Identifier: Apache-2.0
// The SQLite engine of io/database.hpp: a file, opened with the C API.
#include <fmt/format.h>
#include <sqlite3.h>

#include <cerrno>
#include <cstring>

#include <sys/stat.h>

#include "io/database_engines.hpp"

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

class SqliteConnection;

class SqliteStatement final : public StatementBackend {
public:
    SqliteStatement(SqliteConnection& db, const std::string& sql);
    ~SqliteStatement() override { sqlite3_finalize(stmt_); }
    SqliteStatement(const SqliteStatement&) = delete;
    SqliteStatement& operator=(const SqliteStatement&) = delete;

    void bind_integer(int index, std::int64_t value) override { check(sqlite3_bind_int64(stmt_, index, value)); }
    void bind_real(int index, double value) override { check(sqlite3_bind_double(stmt_, index, value)); }
    void bind_text(int index, const std::string& value) override {
        check(sqlite3_bind_text(stmt_, index, value.c_str(), static_cast<int>(value.size()), SQLITE_TRANSIENT));
    }
    void bind_null(int index) override { check(sqlite3_bind_null(stmt_, index)); }
    bool step() override;
    void reset() override {
        sqlite3_reset(stmt_);
        sqlite3_clear_bindings(stmt_);
    }
    bool is_null(int column) const override { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }
    std::int64_t integer(int column) const override { return sqlite3_column_int64(stmt_, column); }
    double real(int column) const override { return sqlite3_column_double(stmt_, column); }
    std::string text(int column) const override {
        const unsigned char* t = sqlite3_column_text(stmt_, column);
        return t ? std::string(reinterpret_cast<const char*>(t), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)))
                 : std::string();
    }

private:
    void check(int rc);
    SqliteConnection& db_;
    sqlite3_stmt* stmt_ = nullptr;
};

class SqliteConnection final : public DatabaseBackend {
public:
    SqliteConnection(const std::string& path, Database::Mode mode);
    ~SqliteConnection() override { sqlite3_close_v2(db_); }
    SqliteConnection(const SqliteConnection&) = delete;
    SqliteConnection& operator=(const SqliteConnection&) = delete;

    Dialect dialect() const override { return Dialect::SQLite; }
    const std::string& name() const override { return path_; }
    void exec(const std::string& sql) override {
        char* error = nullptr;
        if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
            sqlite3_free(error);
            fail("database error");
        }
    }
    std::unique_ptr<StatementBackend> prepare(const std::string& sql) override {
        return std::make_unique<SqliteStatement>(*this, sql);
    }
    // IMMEDIATE takes the write lock at once: two writers never both read, then collide.
    void begin_write() override { exec("BEGIN IMMEDIATE"); }
    // A deferred transaction reads from the snapshot of its first read (WAL mode).
    void begin_read() override { exec("BEGIN"); }
    void commit() override { exec("COMMIT"); }
    void rollback() noexcept override { sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr); }

    sqlite3* handle() const { return db_; }
    [[noreturn]] void fail(const std::string& what) const;

private:
    sqlite3* db_ = nullptr;
    std::string path_;
};

SqliteConnection::SqliteConnection(const std::string& path, Database::Mode mode) : path_(path) {
    // SQLite reads "file:...?options" as a URI (nolock=1 and immutable=1 would switch off its
    // locking) and ":memory:" as a database that vanishes at the end of the command.
    if (path.rfind("file:", 0) == 0 || path == ":memory:" || path.empty())
        throw DatabaseError(
            fmt::format("'{}': a database is a file path; SQLite's URIs and in-memory databases are not taken (for a "
                        "file of that name, put ./ in front of it)",
                        path));
    for (const char* side : {"", "-journal", "-wal", "-shm"}) require_regular_or_absent(path + side, path);
    int flags = mode == Database::Mode::ReadOnly    ? SQLITE_OPEN_READONLY
                : mode == Database::Mode::ReadWrite ? SQLITE_OPEN_READWRITE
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

void SqliteConnection::fail(const std::string& what) const {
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

SqliteStatement::SqliteStatement(SqliteConnection& db, const std::string& sql) : db_(db) {
    if (sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) db.fail("cannot prepare a query");
}

void SqliteStatement::check(int rc) {
    if (rc != SQLITE_OK) db_.fail("bind failed");
}

bool SqliteStatement::step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    db_.fail("query failed");
}

}  // namespace

std::unique_ptr<DatabaseBackend> open_sqlite(const std::string& path, Database::Mode mode) {
    return std::make_unique<SqliteConnection>(path, mode);
}

}  // namespace asmplan
