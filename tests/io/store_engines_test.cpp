// SPDX-License-Identifier: Apache-2.0
// The store across engines: the same schema in SQLite and PostgreSQL version by version,
// `db copy` SQLite -> PostgreSQL -> SQLite giving back every byte, eight processes writing at
// once losing nothing, and what a PostgreSQL server can get wrong (support/store_location.hpp
// says where the server comes from).
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <cstring>
#include <map>
#include <set>
#include <thread>

#include "cli/cli.hpp"
#include "io/product_json.hpp"
#include "io/resource_json.hpp"
#include "io/store_copy.hpp"
#include "io/workcell_json.hpp"
#include "util/program.hpp"
#include "../support/binary_dir.hpp"
#include "../support/cli_run.hpp"
#include "../support/paths.hpp"
#include "../support/store_location.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;
using testing::StoreLocation;

const std::vector<std::string> bundled{"motor_drive",       "punching_machine", "fourteen_component",
                                       "eccentric_milling", "wall_rack",        "rocker_arm"};

#define REQUIRE_POSTGRESQL() \
    if (testing::postgresql_server().empty()) GTEST_SKIP() << testing::no_postgresql_server

// Each table's columns in order, as the engine describes them.
std::map<std::string, std::vector<std::string>> columns_of(Database& db) {
    std::map<std::string, std::vector<std::string>> out;
    if (db.dialect() == Dialect::SQLite) {
        Statement s = db.prepare(
            "SELECT m.name, c.name FROM sqlite_master m JOIN pragma_table_info(m.name) c WHERE m.type = 'table' ORDER BY "
            "m.name, c.cid");
        while (s.step()) out[s.text(0)].push_back(s.text(1));
    } else {
        Statement s = db.prepare(
            "SELECT table_name, column_name FROM information_schema.columns WHERE table_schema = current_schema() AND "
            "table_name <> 'asmplan_schema' ORDER BY table_name, ordinal_position");
        while (s.step()) out[s.text(0)].push_back(s.text(1));
    }
    return out;
}

TEST(StoreEngines, BothEnginesHaveTheSameTablesAndColumnsAtEveryVersion) {
    REQUIRE_POSTGRESQL();
    testing::ScratchDir dir("asmplan_engines");
    for (int version = 1; version <= store_schema_version; ++version) {
        StoreLocation sqlite(Dialect::SQLite, dir.path(""), "v" + std::to_string(version));
        StoreLocation postgres(Dialect::PostgreSQL, dir.path(""), "v" + std::to_string(version));
        ProductStore::init(sqlite.location(), version);
        ProductStore::init(postgres.location(), version);
        Database a(sqlite.location(), Database::Mode::ReadOnly);
        Database b(postgres.location(), Database::Mode::ReadOnly);
        EXPECT_EQ(columns_of(a), columns_of(b)) << "version " << version;
        // Migrated forward, each engine's older store has the columns of a new one.
        if (version < store_schema_version) {
            ProductStore(sqlite.location(), true);
            ProductStore(postgres.location(), true);
            StoreLocation fresh(Dialect::SQLite, dir.path(""), "fresh" + std::to_string(version));
            ProductStore::init(fresh.location());
            Database latest(fresh.location(), Database::Mode::ReadOnly);
            Database migrated_a(sqlite.location(), Database::Mode::ReadOnly);
            Database migrated_b(postgres.location(), Database::Mode::ReadOnly);
            EXPECT_EQ(columns_of(migrated_a), columns_of(latest)) << "SQLite from version " << version;
            EXPECT_EQ(columns_of(migrated_b), columns_of(latest)) << "PostgreSQL from version " << version;
        }
    }
}

// Everything a store gives back, as text: what the copies must reproduce byte for byte.
std::map<std::string, std::string> contents(const std::string& db) {
    std::map<std::string, std::string> out;
    auto cli = [&](const std::vector<std::string>& args) {
        const auto r = testing::run(args);
        EXPECT_EQ(r.code, exit_ok) << r.err;
        return r.out;
    };
    out["list"] = cli({"db", "list", db, "--json"});
    ProductStore store(db, false);
    std::string resources;
    for (const Resource& r : store.load_resources().resources) resources += resource_to_json(r).dump() + "\n";
    out["resources"] = resources;
    for (const auto& p : store.list_products()) {
        out["export " + p.name] = cli({"db", "export", db, p.name});
        out["plans " + p.name] = cli({"db", "plans", db, p.name, "--json"});
        std::string programs;
        for (const SavedPlan& plan : store.list_plans(p.name)) programs += plan.program + "\n----\n";
        out["programs " + p.name] = programs;
        if (const auto cell = store.load_workcell(p.name)) out["workcell " + p.name] = workcell_to_json(*cell).dump();
    }
    return out;
}

class CopyTest : public ::testing::TestWithParam<Dialect> {};

INSTANTIATE_TEST_SUITE_P(Engines, CopyTest, ::testing::Values(Dialect::SQLite, Dialect::PostgreSQL),
                         [](const ::testing::TestParamInfo<Dialect>& info) { return testing::dialect_name(info.param); });

TEST_P(CopyTest, ACopyThereAndBackGivesBackEveryByte) {
    if (GetParam() == Dialect::PostgreSQL) REQUIRE_POSTGRESQL();
    testing::ScratchDir dir("asmplan_copy");
    StoreLocation first(Dialect::SQLite, dir.path(""), "first");
    StoreLocation middle(GetParam(), dir.path(""), "middle");
    StoreLocation last(Dialect::SQLite, dir.path(""), "last");
    const std::string a = first.location();
    auto ok = [](const std::vector<std::string>& args) {
        const auto r = testing::run(args);
        ASSERT_EQ(r.code, exit_ok) << r.err;
    };
    ok({"db", "init", a});
    ok({"db", "import-resources", a, std::string(ASMPLAN_DATA_DIR) + "/resources/catalogue.json"});
    for (const auto& name : bundled) {
        ok({"db", "import", a, testing::product_path(name), "--add-tools"});
        ok({"db", "import-workcell", a, name, std::string(ASMPLAN_DATA_DIR) + "/workcells/" + name + ".json"});
    }
    // Plans with programs, plans of other algorithms, and a deleted one: ids with a gap.
    ok({"plan", "--db", a, "--product", "punching_machine", "--save", "--out", dir.path("p1")});
    ok({"plan", "--db", a, "--product", "motor_drive", "--save", "--out", dir.path("p2")});
    ok({"solve", "--db", a, "--product", "rocker_arm", "--save"});
    ok({"solve", "--db", a, "--product", "punching_machine", "--algo", "ga", "--seed", "7", "--save"});
    ok({"solve", "--db", a, "--product", "fourteen_component", "--algo", "sa", "--seed", "3", "--save"});
    ASSERT_TRUE(ProductStore(a, true).delete_plan("rocker_arm", 3));
    for (const std::string& next : {middle.location(), last.location()}) ok({"db", "init", next});
    {
        ProductStore from(a, false), to(middle.location(), true);
        const StoreCopyCounts n = copy_store(from, to);
        EXPECT_EQ(n.products, bundled.size());
        EXPECT_EQ(n.workcells, bundled.size());
        EXPECT_EQ(n.plans, 4u);
    }
    ok({"db", "copy", middle.location(), last.location()});
    const auto original = contents(a);
    EXPECT_EQ(contents(middle.location()), original);
    EXPECT_EQ(contents(last.location()), original);
    // The next plan saved in a copy follows the copied ids (5 was the last), as in the original.
    for (const std::string& db : {a, middle.location()}) {
        ok({"solve", "--db", db, "--product", "wall_rack", "--save"});
        EXPECT_EQ(ProductStore(db, false).list_plans("wall_rack").back().id, 6) << db;
    }
    // A copy goes into a new store only: nothing is merged into one that holds anything.
    const auto r = testing::run({"db", "copy", a, last.location()});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("is not empty"), std::string::npos) << r.err;
    EXPECT_EQ(contents(last.location()), original);
}

class ConcurrentWriters : public ::testing::TestWithParam<Dialect> {};

INSTANTIATE_TEST_SUITE_P(Engines, ConcurrentWriters, ::testing::Values(Dialect::SQLite, Dialect::PostgreSQL),
                         [](const ::testing::TestParamInfo<Dialect>& info) { return testing::dialect_name(info.param); });

// Eight asmplan processes at once, four importing products and four planning and saving
// plans, five times each: every product and every plan is there afterwards, once.
TEST_P(ConcurrentWriters, EightProcessesLoseNothing) {
    if (GetParam() == Dialect::PostgreSQL) REQUIRE_POSTGRESQL();
    testing::ScratchDir dir("asmplan_writers");
    StoreLocation store(GetParam(), dir.path(""), "shared");
    const std::string db = store.location();
    ASSERT_EQ(testing::run({"db", "init", db}).code, exit_ok);
    ASSERT_EQ(testing::run({"db", "import", db, testing::product_path("motor_drive"), "--add-tools"}).code, exit_ok);
    const std::string program = testing::binary_dir() + "/asmplan";
    const Product punching = read_product_file(testing::product_path("punching_machine"));
    constexpr int processes = 8, rounds = 5;
    std::vector<std::vector<std::vector<std::string>>> commands(processes);
    for (int k = 0; k < processes; ++k)
        for (int r = 0; r < rounds; ++r) {
            const std::string tag = std::to_string(k) + "_" + std::to_string(r);
            if (k % 2 == 0) {
                Product copy = punching;
                copy.name = "punching_" + tag;
                const std::string file = dir.path(copy.name + ".json");
                write_product_file(file, copy);
                commands[static_cast<std::size_t>(k)].push_back({program, "db", "import", db, file, "--add-tools"});
            } else {
                commands[static_cast<std::size_t>(k)].push_back({program, "plan", "--db", db, "--product", "motor_drive",
                                                                 "--seed", std::to_string(100 * k + r), "--save", "--out",
                                                                 dir.path("out_" + tag)});
            }
        }
    std::vector<std::string> failures(processes);
    std::vector<std::thread> threads;
    for (int k = 0; k < processes; ++k)
        threads.emplace_back([&, k] {
            for (const auto& argv : commands[static_cast<std::size_t>(k)]) {
                ProgramRun run;
                run.argv = argv;
                run.seconds = 300;
                const ProgramOutcome outcome = run_program(run);
                if (outcome.exit_code != 0) failures[static_cast<std::size_t>(k)] += argv[1] + ": " + outcome.error + "\n";
            }
        });
    for (auto& t : threads) t.join();
    for (const auto& f : failures) EXPECT_EQ(f, "");
    ProductStore after(db, false);
    const auto products = after.list_products();
    EXPECT_EQ(products.size(), 1u + processes / 2 * rounds);
    const auto plans = after.list_plans("motor_drive");
    ASSERT_EQ(plans.size(), static_cast<std::size_t>(processes / 2 * rounds));
    std::set<std::uint64_t> seeds;
    std::set<std::int64_t> ids;
    for (const SavedPlan& p : plans) {
        seeds.insert(p.seed);
        ids.insert(p.id);
        EXPECT_FALSE(p.program.empty());
    }
    EXPECT_EQ(seeds.size(), plans.size());
    EXPECT_EQ(ids.size(), plans.size());
    for (const auto& p : products)
        if (p.name != "motor_drive") EXPECT_EQ(p.parts, 16) << p.name;
}

// What only a server can get wrong.
TEST(PostgresqlStore, ServersDatabasesAndSchemasThatAreNotStores) {
    REQUIRE_POSTGRESQL();
    testing::ScratchDir dir("asmplan_pg");
    // A server that is not there: the URI (without its password) and libpq's reason, exit 2.
    auto r = testing::run({"db", "list", "postgresql://planner:secret@/asmplan?host=" + dir.path("nowhere")});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("cannot connect to the PostgreSQL server"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("postgresql://planner@/asmplan"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("secret"), std::string::npos) << r.err;
    r = testing::run({"db", "list", "postgresql:///asmplan?host=" + dir.path("nowhere") + "&password=secret"});
    EXPECT_EQ(r.err.find("secret"), std::string::npos) << r.err;
    // An empty schema: no store yet, and how to make one.
    StoreLocation empty(Dialect::PostgreSQL, dir.path(""), "empty");
    r = testing::run({"db", "list", empty.location()});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("holds no asmplan store (create one with `asmplan db init"), std::string::npos) << r.err;
    // Another application's tables: not a store, and db init does not write among them.
    StoreLocation other(Dialect::PostgreSQL, dir.path(""), "other");
    Database(other.location(), Database::Mode::ReadWrite).exec("CREATE TABLE orders (id INTEGER)");
    r = testing::run({"db", "list", other.location()});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("is a PostgreSQL database but not an asmplan store"), std::string::npos) << r.err;
    r = testing::run({"db", "init", other.location()});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("already holds 1 table(s)"), std::string::npos) << r.err;
    // A search path naming no schema.
    const std::string server = testing::postgresql_server();
    r = testing::run(
        {"db", "init", server + (server.find('?') == std::string::npos ? "?" : "&") + "options=-csearch_path%3Dnosuch"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("names no schema that exists"), std::string::npos) << r.err;
    // A store of a newer asmplan is read by none of this one's commands.
    StoreLocation newer(Dialect::PostgreSQL, dir.path(""), "newer");
    ProductStore::init(newer.location());
    Database(newer.location(), Database::Mode::ReadWrite).exec("UPDATE asmplan_schema SET version = 99");
    r = testing::run({"db", "list", newer.location()});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("schema version 99 was written by a newer asmplan"), std::string::npos) << r.err;
}

TEST(PostgresqlStore, AReadingCommandCannotWriteAndARuleOfTheSchemaIsEnforced) {
    REQUIRE_POSTGRESQL();
    testing::ScratchDir dir("asmplan_pg");
    StoreLocation store(Dialect::PostgreSQL, dir.path(""), "plant");
    ProductStore::init(store.location());
    {
        Database reader(store.location(), Database::Mode::ReadOnly);
        try {
            reader.exec("INSERT INTO products (name) VALUES ('x')");
            ADD_FAILURE() << "a read-only connection wrote";
        } catch (const DatabaseError& e) {
            EXPECT_NE(std::string(e.what()).find("opened read-only"), std::string::npos) << e.what();
        }
    }
    Database writer(store.location(), Database::Mode::ReadWrite);
    try {
        writer.exec("INSERT INTO products (name, provenance) VALUES ('x', 'not json')");
        ADD_FAILURE() << "bad JSON was stored";
    } catch (const DatabaseError& e) {
        EXPECT_NE(std::string(e.what()).find("json"), std::string::npos) << e.what();
    }
    try {
        writer.exec("INSERT INTO products (name) VALUES ('')");
        ADD_FAILURE() << "an empty name was stored";
    } catch (const DatabaseError& e) {
        EXPECT_NE(std::string(e.what()).find("breaks a rule of the database schema"), std::string::npos) << e.what();
    }
    // A role that may only read plans from the store but cannot save into it, told why.
    ProductStore(store.location(), true).import_product(read_product_file(testing::product_path("motor_drive")), [] {
        ImportOptions o;
        o.add_tools = true;
        return o;
    }());
    const std::string reader = "reader_" + std::to_string(::getpid());
    const std::string schema = store.location().substr(store.location().rfind("%3D") + 3);
    {
        Database admin(testing::postgresql_server(), Database::Mode::ReadWrite);
        admin.exec("DROP ROLE IF EXISTS " + reader + "; CREATE ROLE " + reader + " LOGIN; GRANT USAGE ON SCHEMA " + schema +
                   " TO " + reader + "; GRANT SELECT ON ALL TABLES IN SCHEMA " + schema + " TO " + reader);
    }
    const std::string as_reader = store.location() + "&user=" + reader;
    auto r = testing::run({"solve", "--db", as_reader, "--product", "motor_drive", "--json"});
    EXPECT_EQ(r.code, exit_ok) << r.err;
    r = testing::run({"solve", "--db", as_reader, "--product", "motor_drive", "--save"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("the server refused: permission denied for table plans"), std::string::npos) << r.err;
    EXPECT_EQ(ProductStore(store.location(), false).list_plans("motor_drive").size(), 0u);
    {
        Database admin(testing::postgresql_server(), Database::Mode::ReadWrite);
        admin.exec("DROP OWNED BY " + reader + "; DROP ROLE " + reader);
    }
    // Floats keep every bit through the server (text both ways, shortest exact form).
    const double awkward[] = {0.1, 1.0 / 3.0, 1e-300, 6.02214076e23, -0.0, 4.9406564584124654e-324};
    for (double v : awkward) {
        Statement s = writer.prepare("SELECT ?::double precision");
        s.bind(1, v);
        ASSERT_TRUE(s.step());
        const double back = s.real(0);
        EXPECT_EQ(std::memcmp(&back, &v, sizeof v), 0) << v;
    }
}

}  // namespace
}  // namespace asmplan
