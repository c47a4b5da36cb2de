// SPDX-License-Identifier: Apache-2.0
// Issue 31, item 3: every file the program opens as a database (and the database's side files),
// a product, a STEP file, a program, rules, a workcell, a catalogue, a plan or a comparison is a
// regular file or a clear error (exit 2, the file named), found before any open that would block:
// a FIFO in its place makes no command hang (ctest's timeout would fail this test if one did).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "../support/cli_run.hpp"
#include "../support/paths.hpp"
#include "planning/cad_import.hpp"
#include "util/errors.hpp"

namespace asmplan {
namespace {

void expect_refused(const testing::CliResult& r, const std::string& file, const std::string& words) {
    EXPECT_EQ(r.code, exit_bad_input) << r.out << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
}

TEST(BlockingOpen, AFifoInPlaceOfAnyInputIsRefusedAtOnce) {
    testing::ScratchDir dir("asmplan_fifo");
    auto fifo = [&](const std::string& name) {
        const std::string path = dir.path(name);
        EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0) << path;
        return path;
    };
    const std::string product = testing::product_path("motor_drive");
    const std::string sequence = "1,5,3,2,11,7,8,4,9,12,6,10";
    const std::string db = fifo("plant.db");
    expect_refused(testing::run({"db", "list", db}), db, "not a regular file");
    expect_refused(testing::run({"db", "list", "--db", db}), db, "not a regular file");
    expect_refused(testing::run({"check", "--db", db, "--product", "motor_drive"}), db, "not a regular file");
    // (A build without the server has a serve command that takes no options.)
    if (testing::run({"serve", "--help"}).out.find("--db") != std::string::npos)
        expect_refused(testing::run({"serve", "--db", db, "--port", "0"}), db, "not a regular file");
    expect_refused(testing::run({"db", "import", db, product}), db, "not a regular file");
    for (const char* name : {"p.json", "p.stp", "p.sop"}) {
        const std::string p = fifo(name);
        // A build without CAD refuses a STEP file by its name, before opening it.
        expect_refused(testing::run({"check", p}), p,
                       std::string(name) == "p.stp" && !cad_import_available() ? "without CAD support" : "not a regular file");
    }
    const std::string job = fifo("MOTOR.JBI");
    expect_refused(testing::run({"program", "--check", job}), job, "not a regular file");
    const std::string json_file = fifo("input.json");
    expect_refused(testing::run({"report", product, "--plan", json_file, "--out", dir.path("r.html")}), json_file,
                   "not a regular file");
    expect_refused(testing::run({"report", product, "--compare", json_file, "--out", dir.path("r.html")}), json_file,
                   "not a regular file");
    expect_refused(testing::run({"plan", product, "--workcell", json_file}), json_file, "not a regular file");
    expect_refused(testing::run({"select-tools", product, "--catalogue", json_file}), json_file, "not a regular file");
    const std::string rules = fifo("rules.clp");
    expect_refused(testing::run({"taskplan", product, "--sequence", sequence, "--rules", rules}), rules, "not a regular file");
    EXPECT_TRUE(std::filesystem::is_fifo(db)) << "nothing replaced the FIFO";
}

// SQLite opens a rollback journal or a write-ahead log beside the database: a FIFO there would
// block the first write, or the first read after a crash.
TEST(BlockingOpen, AFifoBesideTheDatabaseIsRefusedToo) {
    testing::ScratchDir dir("asmplan_fifo");
    const std::string db = dir.path("plant.db");
    ASSERT_EQ(testing::run({"db", "init", db}).code, exit_ok);
    ASSERT_EQ(testing::run({"db", "import", db, testing::product_path("motor_drive"), "--add-tools"}).code, exit_ok);
    for (const char* side : {"-journal", "-wal"}) {
        const std::string path = db + side;
        ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
        expect_refused(testing::run({"db", "list", db}), path, "side file");
        std::filesystem::remove(path);
    }
    EXPECT_EQ(testing::run({"db", "list", db}).code, exit_ok);
}

}  // namespace
}  // namespace asmplan
