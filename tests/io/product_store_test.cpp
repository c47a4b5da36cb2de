// SPDX-License-Identifier: Apache-2.0
// The product store on both engines (SQLite, and PostgreSQL when a test server is given,
// support/store_location.hpp): round trips, atomic imports, concurrent processes, migrations;
// and SQLite's own bad files.
#include "io/workcell_json.hpp"
#include "io/product_store.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/cli.hpp"
#include "io/product_json.hpp"
#include "io/resource_json.hpp"
#include "util/errors.hpp"
#include "../support/paths.hpp"
#include "../support/binary_dir.hpp"
#include "../support/store_location.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> bundled{"motor_drive", "punching_machine", "fourteen_component", "eccentric_milling",
                                       "wall_rack", "rocker_arm"};

class StoreFixture : public ::testing::Test {
protected:
    virtual Dialect dialect() const = 0;
    void SetUp() override {
        if (dialect() == Dialect::PostgreSQL && testing::postgresql_server().empty())
            GTEST_SKIP() << testing::no_postgresql_server;
        std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        for (char& c : name)
            if (c == '/') c = '_';
        dir_ = fs::temp_directory_path() / ("asmplan_store_" + std::to_string(::getpid()) + "_" + name);
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        store_ = std::make_unique<testing::StoreLocation>(dialect(), dir_.string(), "plant");
        db_ = store_->location();
    }
    void TearDown() override {
        store_.reset();
        fs::remove_all(dir_);
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    int cli(const std::vector<std::string>& args, std::string* err = nullptr, std::string* out = nullptr) {
        std::ostringstream o, e;
        const int code = run_cli(args, o, e);
        if (err) *err = e.str();
        if (out) *out = o.str();
        return code;
    }
    fs::path dir_;
    std::unique_ptr<testing::StoreLocation> store_;
    std::string db_;
};

class StoreTest : public StoreFixture, public ::testing::WithParamInterface<Dialect> {
protected:
    Dialect dialect() const override { return GetParam(); }
};

INSTANTIATE_TEST_SUITE_P(Engines, StoreTest, ::testing::Values(Dialect::SQLite, Dialect::PostgreSQL),
                         [](const ::testing::TestParamInfo<Dialect>& info) { return testing::dialect_name(info.param); });

// What only an SQLite file can be: a URI SQLite would misread, a damaged or foreign file.
class SqliteStoreTest : public StoreFixture {
protected:
    Dialect dialect() const override { return Dialect::SQLite; }
};

TEST_P(StoreTest, RoundTripOfEveryBundledProductIsByteForByte) {
    ProductStore::init(db_);
    ProductStore store(db_, true);
    for (const auto& name : bundled) {
        const Product p = read_product_file(testing::product_path(name));
        ImportOptions o;
        o.add_tools = true;
        store.import_product(p, o);
    }
    for (const auto& name : bundled) {
        const Product p = read_product_file(testing::product_path(name));
        // nlohmann::json keeps object keys sorted, so dump() is the sorted form.
        EXPECT_EQ(product_to_json(store.load_product(name)).dump(2), product_to_json(p).dump(2)) << name;
    }
    // The CLI export writes the same text.
    std::string out;
    ASSERT_EQ(cli({"db", "export", db_, "punching_machine"}, nullptr, &out), exit_ok);
    EXPECT_EQ(out, product_to_json(read_product_file(testing::product_path("punching_machine"))).dump(2) + "\n");
}

// SQLite would take "file:...?nolock=1" as a URI with options (no locking) and ":memory:" as a
// database that is gone when the command ends (issue 31): both are refused, and no file appears.
TEST_F(SqliteStoreTest, SqliteUrisAndInMemoryDatabasesAreRefused) {
    const std::string uri = "file:" + db_ + "?nolock=1";
    for (const std::string& name : {uri, std::string(":memory:")}) {
        std::string err;
        EXPECT_EQ(cli({"db", "init", name}, &err), 2) << name;
        EXPECT_NE(err.find("a database is a file path"), std::string::npos) << err;
        EXPECT_THROW(ProductStore::init(name), InputError);
    }
    EXPECT_FALSE(fs::exists(db_));
    // The same name with ./ in front is a file.
    EXPECT_EQ(cli({"db", "init", (dir_ / "." / ":memory:").string()}), 0);
    EXPECT_TRUE(fs::exists(dir_ / ":memory:"));
}

TEST_P(StoreTest, RoundTripKeepsAttributesInterferenceTransitionAndSubassemblies) {
    Product p = read_product_file(std::string(ASMPLAN_DATA_DIR) + "/../tests/data/wall_rack_as_printed.json");
    // That file has no feasible sequence but is structurally valid, so it can be stored.
    p.name = "rack";
    p.parts[0].attributes.mass = 1.25;
    p.parts[0].attributes.shape = "cuboidal";
    p.parts[1].attributes.head_type = "hexagonal";
    p.transition_cost = RealMatrix(8, std::vector<double>(8, 0.5));
    p.subassemblies.push_back({"S1", {2, 1}});
    p.parts[2].directions = {Direction::MinusZ, Direction::PlusX};
    ProductStore::init(db_);
    ProductStore store(db_, true);
    ImportOptions o;
    o.add_tools = true;
    store.import_product(p, o);
    EXPECT_EQ(product_to_json(store.load_product("rack")), product_to_json(p));
}

TEST_P(StoreTest, AFailedImportLeavesNoPartialProduct) {
    ProductStore::init(db_);
    ProductStore store(db_, true);
    ImportOptions o;
    o.add_tools = true;
    store.import_product(read_product_file(testing::product_path("motor_drive")), o);
    o.after_row = [](int rows) {
        if (rows == 25) throw std::runtime_error("injected failure");
    };
    EXPECT_THROW(store.import_product(read_product_file(testing::product_path("punching_machine")), o), std::runtime_error);
    EXPECT_FALSE(store.has_product("punching_machine"));
    EXPECT_EQ(store.list_products().size(), 1u);
    Statement parts = store.database().prepare("SELECT count(*) FROM parts");
    ASSERT_TRUE(parts.step());
    EXPECT_EQ(parts.integer(0), 12);  // only the motor drive's
}

TEST_P(StoreTest, AnImportKilledHalfwayLeavesNoPartialProduct) {
    ProductStore::init(db_);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // The child dies in the middle of its transaction, as if killed.
        ProductStore store(db_, true);
        ImportOptions o;
        o.add_tools = true;
        o.after_row = [](int rows) {
            if (rows == 30) ::_exit(9);
        };
        store.import_product(read_product_file(testing::product_path("punching_machine")), o);
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 9);
    ProductStore store(db_, true);
    EXPECT_FALSE(store.has_product("punching_machine"));
    Statement rows = store.database().prepare("SELECT (SELECT count(*) FROM parts) + (SELECT count(*) FROM relations)");
    ASSERT_TRUE(rows.step());
    EXPECT_EQ(rows.integer(0), 0);
    // And the database still takes the import afterwards.
    ImportOptions o;
    o.add_tools = true;
    store.import_product(read_product_file(testing::product_path("punching_machine")), o);
    EXPECT_TRUE(store.has_product("punching_machine"));
}

TEST_P(StoreTest, OneProcessPlansWhileAnotherImports) {
    ASSERT_EQ(cli({"db", "init", db_}), exit_ok);
    ASSERT_EQ(cli({"db", "import", db_, testing::product_path("motor_drive"), "--add-tools"}), exit_ok);
    // The importer: many imports (each its own transaction) of renamed copies.
    const Product punching = read_product_file(testing::product_path("punching_machine"));
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        int failures = 0;
        for (int k = 0; k < 30; ++k) {
            Product copy = punching;
            copy.name = "punching_" + std::to_string(k);
            try {
                ProductStore store(db_, true);
                ImportOptions o;
                o.add_tools = true;
                store.import_product(copy, o);
            } catch (...) {
                ++failures;
            }
        }
        ::_exit(failures == 0 ? 0 : 1);
    }
    // The planner: solves from the database meanwhile, saving each plan.
    int planner_failures = 0;
    for (int k = 0; k < 30; ++k) {
        std::string err;
        // A seed each: the same plan saved twice is one plan (io/plan_store.cpp); here every save must land.
        if (cli({"solve", "--db", db_, "--product", "motor_drive", "--algo", "exact", "--seed", std::to_string(k), "--save"},
                &err) != exit_ok) {
            ++planner_failures;
            ADD_FAILURE() << err;
        }
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_EQ(planner_failures, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    ProductStore store(db_, true);
    EXPECT_EQ(store.list_products().size(), 31u);
    EXPECT_EQ(store.list_plans("motor_drive").size(), 30u);
}

TEST_P(StoreTest, SavedPlansAreListed) {
    ASSERT_EQ(cli({"db", "init", db_}), exit_ok);
    ASSERT_EQ(cli({"db", "import", db_, testing::product_path("punching_machine"), "--add-tools"}), exit_ok);
    ASSERT_EQ(cli({"solve", "--db", db_, "--product", "punching_machine", "--save"}), exit_ok);
    ASSERT_EQ(cli({"solve", "--db", db_, "--product", "punching_machine", "--algo", "ga", "--seed", "3", "--save"}), exit_ok);
    std::string out;
    ASSERT_EQ(cli({"db", "plans", db_, "punching_machine", "--json"}, nullptr, &out), exit_ok);
    const auto j = nlohmann::json::parse(out);
    ASSERT_EQ(j.size(), 2u);
    EXPECT_EQ(j[0]["algorithm"], "exact");
    EXPECT_EQ(j[0]["status"], "optimal");
    EXPECT_EQ(j[1]["algorithm"], "ga");
    EXPECT_EQ(j[1]["seed"], 3);
    EXPECT_EQ(j[0]["metrics"]["direction_changes"].get<int>() + j[0]["metrics"]["tool_changes"].get<int>(), 9);
    std::string err;
    EXPECT_EQ(cli({"solve", testing::product_path("motor_drive"), "--save"}, &err), exit_bad_input);
    EXPECT_NE(err.find("--save needs --db"), std::string::npos);
}

TEST_F(SqliteStoreTest, BadDatabaseFiles) {
    std::string err;
    // A file that is not a database.
    std::ofstream(path("text.db")) << "this is not a database, just text that is long enough to look like a header....";
    EXPECT_EQ(cli({"db", "list", path("text.db")}, &err), exit_bad_input);
    EXPECT_NE(err.find("text.db"), std::string::npos);
    EXPECT_NE(err.find("not a database"), std::string::npos) << err;
    // The file is left as it was.
    std::ifstream in(path("text.db"));
    std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(content.rfind("this is not a database", 0), 0u);
    // A missing file.
    EXPECT_EQ(cli({"db", "list", path("missing.db")}, &err), exit_bad_input);
    EXPECT_NE(err.find("no such database"), std::string::npos) << err;
    // An SQLite file of another application.
    {
        Database other(path("other.db"), Database::Mode::Create);
        other.exec("CREATE TABLE t (x)");
    }
    EXPECT_EQ(cli({"db", "list", path("other.db")}, &err), exit_bad_input);
    EXPECT_NE(err.find("not an asmplan database"), std::string::npos) << err;
    // A newer schema.
    ProductStore::init(db_);
    {
        Database raw(db_, Database::Mode::ReadWrite);
        raw.exec("PRAGMA user_version = 99");
    }
    EXPECT_EQ(cli({"db", "list", db_}, &err), exit_bad_input);
    EXPECT_NE(err.find("schema version 99 was written by a newer asmplan"), std::string::npos) << err;
    // init never overwrites.
    EXPECT_EQ(cli({"db", "init", db_}, &err), exit_bad_input);
    EXPECT_NE(err.find("already exists"), std::string::npos);
}

TEST_F(SqliteStoreTest, TruncatedDatabase) {
    ASSERT_EQ(cli({"db", "init", db_}), exit_ok);
    for (const auto& name : bundled) ASSERT_EQ(cli({"db", "import", db_, testing::product_path(name), "--add-tools"}), exit_ok);
    const auto size = fs::file_size(db_);
    ASSERT_GT(size, 8192u);
    fs::copy_file(db_, path("cut.db"));
    fs::resize_file(path("cut.db"), size / 2);
    std::string err;
    const int code = cli({"db", "export", path("cut.db"), "punching_machine"}, &err);
    EXPECT_EQ(code, exit_bad_input);
    EXPECT_NE(err.find("cut.db"), std::string::npos) << err;
    EXPECT_NE(err.find("damaged"), std::string::npos) << err;
}

TEST_P(StoreTest, DuplicateNamesAndUnknownToolsAreRefused) {
    ASSERT_EQ(cli({"db", "init", db_}), exit_ok);
    std::string err;
    EXPECT_EQ(cli({"db", "import", db_, testing::product_path("motor_drive")}, &err), exit_bad_input);
    EXPECT_NE(err.find("parts[0].tools[0]: unknown tool reference 'A'"), std::string::npos) << err;
    ASSERT_EQ(cli({"db", "import", db_, testing::product_path("motor_drive"), "--add-tools"}), exit_ok);
    EXPECT_EQ(cli({"db", "import", db_, testing::product_path("motor_drive"), "--add-tools"}, &err), exit_bad_input);
    EXPECT_NE(err.find("a product named 'motor_drive' already exists"), std::string::npos) << err;
    EXPECT_EQ(cli({"db", "import", db_, testing::product_path("motor_drive"), "--replace"}), exit_ok);
    EXPECT_EQ(cli({"solve", "--db", db_, "--product", "nosuch"}, &err), exit_bad_input);
    EXPECT_NE(err.find("no product named 'nosuch' (products: motor_drive)"), std::string::npos) << err;
    // A product with no feasible sequence is refused with the reason.
    EXPECT_EQ(cli({"db", "import", db_, std::string(ASMPLAN_DATA_DIR) + "/../tests/data/wall_rack_as_printed.json"}, &err),
              exit_no_plan);
    EXPECT_NE(err.find("no feasible sequence"), std::string::npos) << err;
}

TEST_P(StoreTest, OlderSchemasAreMigratedForward) {
    ProductStore::init(db_, 1);
    {
        ProductStore store(db_, true);
        EXPECT_EQ(store.schema_version(), store_schema_version);
    }
    ASSERT_EQ(cli({"db", "import", db_, testing::product_path("motor_drive"), "--add-tools"}), exit_ok);
    ASSERT_EQ(cli({"solve", "--db", db_, "--product", "motor_drive", "--save"}), exit_ok);
}

TEST_P(StoreTest, AVersion3DatabaseTakesShellProductsAfterMigration) {
    // Version 3 had neither the shells table nor subassembly kinds.
    ProductStore::init(db_, 3);
    ASSERT_EQ(cli({"db", "import", db_, testing::product_path("motor_drive"), "--add-tools"}), exit_ok);
    ASSERT_EQ(cli({"db", "import", db_, testing::product_path("rocker_arm")}), exit_ok);
    ProductStore store(db_, true);
    EXPECT_EQ(store.schema_version(), store_schema_version);
    const Product back = store.load_product("rocker_arm");
    ASSERT_TRUE(back.shell);
    EXPECT_EQ(back.subassemblies.back().kind, SubassemblyKind::Radial);
    EXPECT_EQ(product_to_json(back), product_to_json(read_product_file(testing::product_path("rocker_arm"))));
    // A planner reading the stored product finds the same optimum as from the file.
    std::string out;
    ASSERT_EQ(cli({"solve", "--db", db_, "--product", "rocker_arm", "--json"}, nullptr, &out), exit_ok);
    EXPECT_DOUBLE_EQ(nlohmann::json::parse(out)["value"].get<double>(), 3.0);
    ASSERT_EQ(cli({"db", "show", db_, "rocker_arm"}, nullptr, &out), exit_ok);
    EXPECT_NE(out.find("S_r1(8,9,10,11,12,14) radial, S_r2(15) radial"), std::string::npos) << out;
    EXPECT_NE(out.find("±Y (foundation)"), std::string::npos) << out;
}

TEST_P(StoreTest, AVersion4DatabaseTakesVacuumGrippersAfterMigration) {
    // Version 4 required fingers >= 1 and had no cup diameter; its resources and the parts
    // that use them survive the table rebuild.
    ProductStore::init(db_, 4);
    ASSERT_EQ(cli({"db", "import", db_, testing::product_path("motor_drive"), "--add-tools"}), exit_ok);
    ASSERT_EQ(cli({"db", "import-resources", db_, std::string(ASMPLAN_DATA_DIR) + "/resources/catalogue.json"}), exit_ok);
    ProductStore store(db_, true);
    EXPECT_EQ(store.schema_version(), store_schema_version);
    const ResourceCatalogue back = store.load_resources();
    const Resource* cup = back.find("bellows cup 60");
    ASSERT_NE(cup, nullptr);
    EXPECT_EQ(cup->fingers, 0);
    EXPECT_EQ(cup->cup_diameter, 60.0);
    EXPECT_EQ(store.load_product("motor_drive").parts[0].tools, read_product_file(testing::product_path("motor_drive")).parts[0].tools);
}

TEST_P(StoreTest, AShellsRadialDirectionIsStored) {
    ASSERT_EQ(cli({"db", "init", db_}), exit_ok);
    Product product = read_product_file(testing::product_path("rocker_arm"));
    product.shell->radial_direction = Direction::MinusX;
    ProductStore store(db_, true);
    store.import_product(product);
    EXPECT_EQ(store.load_product("rocker_arm").shell->radial_direction, Direction::MinusX);
}

TEST_P(StoreTest, ResourcesImportAndReferences) {
    ASSERT_EQ(cli({"db", "init", db_}), exit_ok);
    ResourceCatalogue c;
    Resource r;
    r.name = "A";
    r.kind = ResourceKind::Gripper;
    r.max_opening = 40;
    c.resources.push_back(r);
    ProductStore store(db_, true);
    store.import_resources(c);
    EXPECT_THROW(store.import_resources(c), DatabaseError);
    store.import_resources(c, true);
    const ResourceCatalogue back = store.load_resources();
    ASSERT_EQ(back.resources.size(), 1u);
    EXPECT_EQ(resource_to_json(back.resources[0]), resource_to_json(r));
}

TEST_P(StoreTest, WorkcellsAreStoredAndUsedForPlanning) {
    ASSERT_EQ(cli({"db", "init", db_}), exit_ok);
    ASSERT_EQ(cli({"db", "import", db_, testing::product_path("motor_drive"), "--add-tools"}), exit_ok);
    const std::string bundled = std::string(ASMPLAN_DATA_DIR) + "/workcells/motor_drive.json";
    Workcell slow = read_workcell_file(bundled);
    slow.name = "slow cell";
    slow.tool_lock_s = 5.0;  // slower tool changes: a longer cycle
    {
        ProductStore store(db_, true);
        EXPECT_FALSE(store.load_workcell("motor_drive"));
        store.save_workcell("motor_drive", slow);
        EXPECT_EQ(workcell_to_json(*store.load_workcell("motor_drive")), workcell_to_json(slow));
    }
    auto cycle = [&](const std::vector<std::string>& args) {
        std::string out;
        EXPECT_EQ(cli(args, nullptr, &out), exit_ok);
        return nlohmann::json::parse(out)["cycle_time"]["total_seconds"].get<double>();
    };
    const double from_db = cycle({"plan", "--db", db_, "--product", "motor_drive", "--json"});
    const double from_file = cycle({"plan", testing::product_path("motor_drive"), "--json"});
    // 8 tool changes and the first mount lock and unlock: (8 * 2 + 1) * (5.0 - 1.0) s more.
    EXPECT_NEAR(from_db - from_file, 17 * 4.0, 1e-6);
    ASSERT_EQ(cli({"db", "import-workcell", db_, "motor_drive", bundled}), exit_ok);
    EXPECT_NEAR(cycle({"plan", "--db", db_, "--product", "motor_drive", "--json"}), from_file, 1e-6);
}

TEST_F(SqliteStoreTest, TheBundledDatabaseWasBuiltFromDataProducts) {
    const std::string built = testing::binary_dir() + "/asmplan.db";
    ASSERT_TRUE(fs::exists(built)) << built;
    fs::copy_file(built, db_);
    ProductStore store(db_, true);
    for (const auto& name : bundled) {
        EXPECT_EQ(product_to_json(store.load_product(name)), product_to_json(read_product_file(testing::product_path(name))));
        ASSERT_TRUE(store.load_workcell(name)) << name;
        EXPECT_EQ(workcell_to_json(*store.load_workcell(name)),
                  workcell_to_json(read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/" + name + ".json")));
    }
}

}  // namespace
}  // namespace asmplan
