// SPDX-License-Identifier: Apache-2.0
// A connection to the product database, whichever engine keeps it: an SQLite file (the
// default, nothing to install) or a PostgreSQL server (a team's shared store). The store
// (io/product_store.hpp) writes one SQL text for both: `?` or `?N` parameters, `RETURNING`,
// `ON CONFLICT ... DO UPDATE`; where the engines differ (the schema's types, how the schema
// version is kept) it asks io/store_schema.hpp. Every engine error becomes a DatabaseError
// naming the database and what the engine said.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "util/errors.hpp"

namespace asmplan {

class DatabaseError : public InputError {
public:
    using InputError::InputError;
};

enum class Dialect { SQLite, PostgreSQL };

/// One prepared statement of an engine; parameters are numbered from 1, columns from 0.
class StatementBackend {
public:
    virtual ~StatementBackend() = default;
    virtual void bind_integer(int index, std::int64_t value) = 0;
    virtual void bind_real(int index, double value) = 0;
    virtual void bind_text(int index, const std::string& value) = 0;
    virtual void bind_null(int index) = 0;
    virtual bool step() = 0;
    virtual void reset() = 0;
    virtual bool is_null(int column) const = 0;
    virtual std::int64_t integer(int column) const = 0;
    virtual double real(int column) const = 0;
    virtual std::string text(int column) const = 0;
};

/// One connection of an engine.
class DatabaseBackend {
public:
    virtual ~DatabaseBackend() = default;
    virtual Dialect dialect() const = 0;
    /// The database as messages name it: the file, or the URI without its password.
    virtual const std::string& name() const = 0;
    virtual void exec(const std::string& sql) = 0;
    virtual std::unique_ptr<StatementBackend> prepare(const std::string& sql) = 0;
    /// A transaction that writes: one writer at a time, waiting for the others.
    virtual void begin_write() = 0;
    /// A transaction that only reads, from one snapshot of the database.
    virtual void begin_read() = 0;
    virtual void commit() = 0;
    virtual void rollback() noexcept = 0;
};

class Statement;

/// A database by its location: `postgresql://...` (or `postgres://...`) is a PostgreSQL
/// server, anything else an SQLite file path.
class Database {
public:
    enum class Mode { ReadOnly, ReadWrite, Create };
    Database(const std::string& location, Mode mode);
    ~Database();
    Database(Database&&) noexcept;
    Database& operator=(Database&&) noexcept;

    void exec(const std::string& sql);
    Statement prepare(const std::string& sql);
    Dialect dialect() const { return backend_->dialect(); }
    const std::string& path() const { return backend_->name(); }
    DatabaseBackend& backend() { return *backend_; }

private:
    friend class Transaction;
    std::unique_ptr<DatabaseBackend> backend_;
    int transaction_depth_ = 0;
};

/// True for the locations Database opens as a PostgreSQL server.
bool is_postgresql_location(const std::string& location);

class Statement {
public:
    explicit Statement(std::unique_ptr<StatementBackend> backend) : backend_(std::move(backend)) {}

    Statement& bind(int index, std::int64_t value) {
        backend_->bind_integer(index, value);
        return *this;
    }
    Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
    Statement& bind(int index, double value) {
        backend_->bind_real(index, value);
        return *this;
    }
    Statement& bind(int index, const std::string& value) {
        backend_->bind_text(index, value);
        return *this;
    }
    Statement& bind(int index, const char* value) { return bind(index, std::string(value)); }
    Statement& bind(int index, std::nullopt_t) {
        backend_->bind_null(index);
        return *this;
    }
    template <typename T>
    Statement& bind(int index, const std::optional<T>& value) {
        return value ? bind(index, *value) : bind(index, std::nullopt);
    }
    /// True while a row is available.
    bool step() { return backend_->step(); }
    /// Runs a statement whose rows (if any) are not needed.
    void run() {
        while (step()) {}
        reset();
    }
    /// Runs an INSERT ... RETURNING id and gives the id.
    std::int64_t insert_returning_id();
    /// Ready to bind and run again; the bindings are cleared.
    void reset() { backend_->reset(); }

    bool is_null(int column) const { return backend_->is_null(column); }
    std::int64_t integer(int column) const { return backend_->integer(column); }
    double real(int column) const { return backend_->real(column); }
    std::string text(int column) const { return backend_->text(column); }
    std::optional<double> optional_real(int column) const {
        return is_null(column) ? std::nullopt : std::optional<double>(real(column));
    }
    std::optional<std::string> optional_text(int column) const {
        return is_null(column) ? std::nullopt : std::optional<std::string>(text(column));
    }

private:
    std::unique_ptr<StatementBackend> backend_;
};

/// A transaction, rolled back unless commit() was called. One inside another joins it: the
/// outer one commits or rolls back the whole (db copy writes a store in one).
class Transaction {
public:
    enum class Kind { Write, Read };
    explicit Transaction(Database& db, Kind kind = Kind::Write);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit();

private:
    Database& db_;
    bool outermost_ = false;
    bool done_ = false;
};

}  // namespace asmplan
