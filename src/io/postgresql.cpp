// SPDX-License-Identifier: Apache-2.0
// The PostgreSQL engine of io/database.hpp, over libpq: a team's shared store on a server.
//
// Values travel as text both ways (floats at full precision: extra_float_digits = 3 gives the
// shortest text that reads back to the same double, PostgreSQL 12 and later), so a copy
// between SQLite and PostgreSQL keeps every number and every string byte for byte. Writers
// take one transaction-scoped advisory lock, the counterpart of SQLite's BEGIN IMMEDIATE: one
// writer at a time, readers never blocked (MVCC); a read transaction is REPEATABLE READ, one
// snapshot for a whole product.
#include <fmt/format.h>
#include <libpq-fe.h>

#include <charconv>
#include <vector>

#include "io/database_engines.hpp"

namespace asmplan {

namespace {

// "ASMP", as SQLite's application id: the lock every asmplan writer of the database takes.
constexpr long long writer_lock_key = 0x41534D50;

// The URI as messages show it: without a password, in the user part or as a parameter.
std::string redacted(const std::string& uri) {
    std::string out = uri;
    const auto scheme = out.find("://");
    if (scheme != std::string::npos) {
        const auto start = scheme + 3;
        const auto end = std::min(out.find_first_of("/?#", start), out.size());
        const auto at = out.rfind('@', end == 0 ? 0 : end - 1);
        if (at != std::string::npos && at >= start) {
            const auto colon = out.find(':', start);
            if (colon != std::string::npos && colon < at) out.erase(colon, at - colon);
        }
    }
    for (std::size_t k = out.find("password="); k != std::string::npos; k = out.find("password=", k + 1)) {
        if (k > 0 && out[k - 1] != '?' && out[k - 1] != '&') continue;
        const auto stop = std::min(out.find('&', k), out.size());
        out.replace(k + 9, stop - (k + 9), "***");
    }
    return out;
}

// SQLite's `?` and `?N` parameters as PostgreSQL's `$N`, outside quoted text; the number of
// parameters is the largest one used.
std::string numbered_parameters(const std::string& sql, int& count) {
    std::string out;
    out.reserve(sql.size() + 16);
    int next = 0;
    count = 0;
    char quote = 0;
    for (std::size_t k = 0; k < sql.size(); ++k) {
        const char c = sql[k];
        if (quote) {
            out += c;
            if (c == quote) quote = 0;
            continue;
        }
        if (c == '\'' || c == '"') {
            quote = c;
            out += c;
            continue;
        }
        if (c != '?') {
            out += c;
            continue;
        }
        int number = 0;
        std::size_t digits = k + 1;
        while (digits < sql.size() && sql[digits] >= '0' && sql[digits] <= '9') number = number * 10 + (sql[digits++] - '0');
        if (digits == k + 1) number = ++next;
        else next = std::max(next, number);
        count = std::max(count, number);
        out += '$';
        out += std::to_string(number);
        k = digits - 1;
    }
    return out;
}

struct ResultDeleter {
    void operator()(PGresult* r) const { PQclear(r); }
};
using Result = std::unique_ptr<PGresult, ResultDeleter>;

class PostgresConnection;

class PostgresStatement final : public StatementBackend {
public:
    PostgresStatement(PostgresConnection& db, const std::string& sql);
    ~PostgresStatement() override;
    PostgresStatement(const PostgresStatement&) = delete;
    PostgresStatement& operator=(const PostgresStatement&) = delete;

    void bind_integer(int index, std::int64_t value) override { slot(index) = std::to_string(value); }
    void bind_real(int index, double value) override { slot(index) = fmt::format("{}", value); }
    void bind_text(int index, const std::string& value) override { slot(index) = value; }
    void bind_null(int index) override { slot(index).reset(); }
    bool step() override;
    void reset() override {
        result_.reset();
        row_ = -1;
        for (auto& p : parameters_) p.reset();
    }
    bool is_null(int column) const override { return PQgetisnull(result_.get(), row_, column) != 0; }
    std::int64_t integer(int column) const override;
    double real(int column) const override;
    std::string text(int column) const override {
        return {PQgetvalue(result_.get(), row_, column), static_cast<std::size_t>(PQgetlength(result_.get(), row_, column))};
    }

private:
    std::optional<std::string>& slot(int index);
    PostgresConnection& db_;
    std::string name_;
    std::vector<std::optional<std::string>> parameters_;
    Result result_;
    int row_ = -1;
};

class PostgresConnection final : public DatabaseBackend {
public:
    PostgresConnection(const std::string& uri, Database::Mode mode);
    ~PostgresConnection() override { PQfinish(conn_); }
    PostgresConnection(const PostgresConnection&) = delete;
    PostgresConnection& operator=(const PostgresConnection&) = delete;

    Dialect dialect() const override { return Dialect::PostgreSQL; }
    const std::string& name() const override { return name_; }
    void exec(const std::string& sql) override { check(Result(PQexec(conn_, sql.c_str())), "database error"); }
    std::unique_ptr<StatementBackend> prepare(const std::string& sql) override {
        return std::make_unique<PostgresStatement>(*this, sql);
    }
    void begin_write() override {
        exec("BEGIN");
        exec(fmt::format("SELECT pg_advisory_xact_lock({})", writer_lock_key));
    }
    void begin_read() override { exec("BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY"); }
    void commit() override { exec("COMMIT"); }
    void rollback() noexcept override {
        if (PQtransactionStatus(conn_) != PQTRANS_IDLE) PQclear(PQexec(conn_, "ROLLBACK"));
    }

    PGconn* handle() const { return conn_; }
    std::string next_statement_name() { return fmt::format("asmplan_{}", ++statements_); }
    // Throws unless the result is a success; gives it back when it is.
    Result check(Result result, const std::string& what);

private:
    PGconn* conn_ = nullptr;
    std::string name_;
    int statements_ = 0;
};

PostgresConnection::PostgresConnection(const std::string& uri, Database::Mode mode) : name_(redacted(uri)) {
    // Given before the URI, so that the URI's own values win; client_encoding after it, as
    // everything asmplan sends and reads is UTF-8.
    const char* keywords[] = {"connect_timeout", "application_name", "dbname", "client_encoding", nullptr};
    const char* values[] = {"10", "asmplan", uri.c_str(), "UTF8", nullptr};
    conn_ = PQconnectdbParams(keywords, values, 1);
    if (conn_ == nullptr) throw DatabaseError(fmt::format("{}: cannot connect: out of memory", name_));
    if (PQstatus(conn_) != CONNECTION_OK) {
        std::string message = PQerrorMessage(conn_);
        while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
        PQfinish(conn_);
        conn_ = nullptr;
        throw DatabaseError(fmt::format("{}: cannot connect to the PostgreSQL server: {}", name_, message));
    }
    // Notices ("relation already exists, skipping") are not the user's business.
    PQsetNoticeProcessor(
        conn_, [](void*, const char*) {}, nullptr);
    exec("SET extra_float_digits = 3");
    // A writer waits for another's transaction, but not for ever.
    exec("SET lock_timeout = '60s'");
    if (mode == Database::Mode::ReadOnly) exec("SET default_transaction_read_only = on");
}

Result PostgresConnection::check(Result result, const std::string& what) {
    const ExecStatusType status = result ? PQresultStatus(result.get()) : PGRES_FATAL_ERROR;
    if (status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK) return result;
    if (PQstatus(conn_) != CONNECTION_OK)
        throw DatabaseError(fmt::format("{}: {}: the connection to the server was lost: {}", name_, what, PQerrorMessage(conn_)));
    const char* state = result ? PQresultErrorField(result.get(), PG_DIAG_SQLSTATE) : nullptr;
    const char* primary = result ? PQresultErrorField(result.get(), PG_DIAG_MESSAGE_PRIMARY) : nullptr;
    const char* detail = result ? PQresultErrorField(result.get(), PG_DIAG_MESSAGE_DETAIL) : nullptr;
    std::string message = primary ? primary : PQerrorMessage(conn_);
    if (detail) message += fmt::format(" ({})", detail);
    const std::string code = state ? state : "";
    if (code == "23514" || code == "23502")
        message = "a value breaks a rule of the database schema (" + message + "); asmplan check should have refused it";
    else if (code == "25006") message = "the database was opened read-only for this command (" + message + ")";
    else if (code == "42501") message = "the server refused: " + message + " (the role needs the rights docs/database.md lists)";
    else if (code == "55P03") message = "another writer held the store for 60 s; nothing was changed (" + message + ")";
    else if (code == "53100") message = "the server's disk is full; the change was rolled back, the database is as it was";
    throw DatabaseError(fmt::format("{}: {}: {}", name_, what, message));
}

PostgresStatement::PostgresStatement(PostgresConnection& db, const std::string& sql) : db_(db), name_(db.next_statement_name()) {
    int count = 0;
    const std::string text = numbered_parameters(sql, count);
    parameters_.resize(static_cast<std::size_t>(count));
    db.check(Result(PQprepare(db.handle(), name_.c_str(), text.c_str(), count, nullptr)), "cannot prepare a query");
}

PostgresStatement::~PostgresStatement() {
    // In a failed transaction the server refuses everything until the rollback; the statement
    // then ends with the connection.
    if (PQstatus(db_.handle()) == CONNECTION_OK && PQtransactionStatus(db_.handle()) != PQTRANS_INERROR)
        PQclear(PQexec(db_.handle(), fmt::format("DEALLOCATE {}", name_).c_str()));
}

std::optional<std::string>& PostgresStatement::slot(int index) {
    if (index < 1 || static_cast<std::size_t>(index) > parameters_.size())
        throw DatabaseError(
            fmt::format("{}: bind failed: parameter {} of a query with {}", db_.name(), index, parameters_.size()));
    return parameters_[static_cast<std::size_t>(index - 1)];
}

bool PostgresStatement::step() {
    if (!result_) {
        std::vector<const char*> values;
        values.reserve(parameters_.size());
        for (const auto& p : parameters_) values.push_back(p ? p->c_str() : nullptr);
        result_ = db_.check(Result(PQexecPrepared(db_.handle(), name_.c_str(), static_cast<int>(values.size()), values.data(),
                                                  nullptr, nullptr, 0)),
                            "query failed");
        row_ = -1;
    }
    return ++row_ < PQntuples(result_.get());
}

std::int64_t PostgresStatement::integer(int column) const {
    const char* v = PQgetvalue(result_.get(), row_, column);
    const char* end = v + PQgetlength(result_.get(), row_, column);
    std::int64_t out = 0;
    if (std::from_chars(v, end, out).ec != std::errc{})
        throw DatabaseError(fmt::format("{}: column {} holds '{}', not an integer", db_.name(), column, std::string(v, end)));
    return out;
}

double PostgresStatement::real(int column) const {
    const char* v = PQgetvalue(result_.get(), row_, column);
    const char* end = v + PQgetlength(result_.get(), row_, column);
    double out = 0;
    if (std::from_chars(v, end, out).ec != std::errc{})
        throw DatabaseError(fmt::format("{}: column {} holds '{}', not a number", db_.name(), column, std::string(v, end)));
    return out;
}

}  // namespace

std::unique_ptr<DatabaseBackend> open_postgresql(const std::string& uri, Database::Mode mode) {
    return std::make_unique<PostgresConnection>(uri, mode);
}

}  // namespace asmplan
