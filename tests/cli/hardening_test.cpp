// SPDX-License-Identifier: Apache-2.0
// Bad input as an attacker or a careless user gives it (docs/reliability.md): each class of
// failure found in the review has a test here, written from its description. The promise held:
// exit code 2 with a message naming the file, the field and the problem; no crash, no hang;
// nothing an input names is overwritten or left half-written.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <csignal>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/cli.hpp"
#include "util/file.hpp"
#include "io/database.hpp"
#include "util/errors.hpp"
#include "robot/program_writer.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CliResult {
    int code;
    std::string out, err;
};

CliResult run(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    const int code = run_cli(args, out, err);
    return {code, out.str(), err.str()};
}

class Scratch {
public:
    Scratch() : path_(fs::temp_directory_path() / ("asmplan_hardening_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++))) {
        fs::create_directories(path_);
    }
    ~Scratch() { fs::remove_all(path_); }
    std::string path(const std::string& name) const { return (path_ / name).string(); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path(name), std::ios::binary) << text;
        return path(name);
    }
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(path_)) out.push_back(e.path().filename().string());
        return out;
    }

private:
    static inline int counter_ = 0;
    fs::path path_;
};

std::string file_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

json bundled_cell() { return json::parse(file_text(std::string(ASMPLAN_DATA_DIR) + "/workcells/motor_drive.json")); }

void expect_bad_input(const CliResult& r, const std::vector<std::string>& fragments) {
    EXPECT_EQ(r.code, exit_bad_input) << r.out << r.err;
    for (const auto& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << "'" << f << "' not in: " << r.err;
}

// --- 1. injection into robot programs --------------------------------------------------------

// The motor drive with its first tool renamed (in the product and the cell) to `tool`.
std::pair<std::string, std::string> renamed_tool(const Scratch& dir, const std::string& tool, const std::string& product_name) {
    json product = json::parse(file_text(testing::product_path("motor_drive")));
    const std::string old = product["parts"][0]["tools"][0];
    for (auto& part : product["parts"])
        for (auto& t : part["tools"])
            if (t == old) t = tool;
    product["name"] = product_name;
    json cell = bundled_cell();
    cell["tool_changer"]["slots"][tool] = cell["tool_changer"]["slots"][old];
    return {dir.write("p.json", product.dump()), dir.write("cell.json", cell.dump())};
}

TEST(Hardening, NamesWithLineBreaksStayInsideComments) {
    Scratch dir;
    const auto [product, cell] = renamed_tool(dir, "A\r\nDOUT OT#(7) ON\r\nCALL JOB:EVIL", "motor\ndef evil():");
    const std::string sequence = "1,2,3,5,7,8,11,4,9,12,6,10";
    // The bundled cell's GP7 speaks INFORM only: the same layout without an arm for URScript
    // (the simple timing model takes every dialect), with the KUKA KR 6 R900 for KRL.
    json armless = json::parse(file_text(cell));
    armless["robot"].erase("arm");
    const std::string armless_cell = dir.write("armless.json", armless.dump());
    json kuka = json::parse(file_text(cell));
    kuka["robot"]["arm"] = "kuka_kr6_r900_sixx";
    const std::string kuka_cell = dir.write("kuka.json", kuka.dump());
    for (const std::string dialect : {"inform", "urscript", "krl"}) {
        const std::string out = dir.path("jobs_" + dialect);
        const CliResult r = run({"program", product, "--sequence", sequence, "--workcell", dialect == "inform" ? cell : dialect == "krl" ? kuka_cell : armless_cell,
                                 "--dialect", dialect, "--out", out, "--date", "2026/01/01 00:00"});
        ASSERT_EQ(r.code, exit_ok) << r.err;
        for (const auto& e : fs::directory_iterator(out)) {
            const std::string text = file_text(e.path().string());
            std::stringstream lines(text);
            std::string line;
            while (std::getline(lines, line)) {
                if (!line.empty() && line.back() == '\r') line.pop_back();
                // The names may be quoted in comments, as text; no other line may carry them.
                const std::size_t first = line.find_first_not_of(' ');
                if (first != std::string::npos && (line[first] == '\'' || line[first] == '#' || line[first] == ';')) continue;
                EXPECT_EQ(line.find("DOUT OT#(7) ON"), std::string::npos) << e.path() << ": " << line;
                EXPECT_NE(line.rfind("DEF evil", 0), 0u) << e.path() << ": " << line;
                EXPECT_NE(line, "CALL JOB:EVIL");
                EXPECT_NE(line.rfind("def evil", 0), 0u) << e.path() << ": " << line;
            }
            if (dialect == "inform" || dialect == "krl") {
                const CliResult check = run({"program", "--check", e.path().string()});
                EXPECT_EQ(check.code, exit_ok) << check.err;
            }
        }
    }
}

TEST(Hardening, AHostileDateIsRefused) {
    Scratch dir;
    for (const std::string date : {"2026/01/01 00:00\r\nCALL JOB:EVIL", "tomorrow", "2026/13/01 00:00"}) {
        const CliResult r = run({"program", testing::product_path("motor_drive"), "--sequence", "1,2,3,5,7,8,11,4,9,12,6,10", "--out",
                                 dir.path("jobs"), "--date", date});
        expect_bad_input(r, {"--date", "YYYY/MM/DD HH:MM"});
        EXPECT_FALSE(fs::exists(dir.path("jobs")));
    }
}

TEST(Hardening, CheckRefusesWhatTheWriterNeverWrites) {
    Scratch dir;
    const std::string out = dir.path("jobs");
    ASSERT_EQ(run({"program", testing::product_path("motor_drive"), "--sequence", "1,2,3,5,7,8,11,4,9,12,6,10", "--out", out, "--date",
                   "2026/01/01 00:00"}).code,
              exit_ok);
    const std::string main_job = file_text(out + "/MOTOR.JBI");
    auto with = [&](const std::string& extra) {
        std::string text = main_job;
        text.insert(text.find("NOP\r\n") + 5, extra);
        return dir.write("bad.JBI", text);
    };
    for (const std::string& injected : {std::string("DOUT OT#(7) ON CALL JOB:EVIL\r\n"), std::string("'") + std::string(40, 'x') + "\r\n",
                                        std::string("'\x1b[2J\r\n"), std::string("WAIT IN#(1)=ON\r\n"), std::string("MOVJ C00000 VJ=50.00 EVIL\r\n"),
                                        std::string("CALL JOB:EVIL ARGF\r\n"), std::string(50000, 'A') + "\r\n"})
        EXPECT_EQ(run({"program", "--check", with(injected)}).code, exit_bad_input) << injected.substr(0, 40);
    std::string npos = main_job;
    npos.replace(npos.find("///NPOS ") + 8, npos.find(',', npos.find("///NPOS ")) - npos.find("///NPOS ") - 8, "99999999999999999999");
    expect_bad_input(run({"program", "--check", dir.write("npos.JBI", npos)}), {"///NPOS", "out of range"});
}

// --- 2. a program silently lost ---------------------------------------------------------------

TEST(Hardening, JobNamesAreUniqueInASet) {
    Scratch dir;
    // Products named like routines, written into one folder: every product's routines are its
    // own jobs, so no file of one set replaces a file of another.
    std::size_t written = 0;
    for (const std::string name : {"init", "opengrp", "toolpick", "closefix"}) {
        json product = json::parse(file_text(testing::product_path("motor_drive")));
        product["name"] = name;
        const std::string path = dir.write(name + ".json", product.dump());
        const std::string out = dir.path("routines");
        const CliResult r = run({"program", path, "--sequence", "1,2,3,5,7,8,11,4,9,12,6,10", "--workcell",
                                 std::string(ASMPLAN_DATA_DIR) + "/workcells/motor_drive.json", "--out", out, "--json"});
        ASSERT_EQ(r.code, exit_ok) << r.err;
        std::size_t files = 0;
        for (const auto& e : fs::directory_iterator(out)) files += e.is_regular_file();
        EXPECT_GT(files, written + 2) << name;
        written = files;
        const std::string main_job = dir.path("routines") + "/" + job_name_for(name) + ".JBI";
        const CliResult check = run({"program", "--check", main_job});
        EXPECT_EQ(check.code, exit_ok) << check.err;
    }
    // Names that agree in their first eight characters get different main jobs.
    std::set<std::string> mains;
    for (const std::string name : {"cnt100000", "cnt1000000"}) {
        json product = json::parse(file_text(testing::product_path("motor_drive")));
        product["name"] = name;
        const std::string path = dir.write(name + ".json", product.dump());
        const std::string out = dir.path("shared");
        ASSERT_EQ(run({"program", path, "--sequence", "1,2,3,5,7,8,11,4,9,12,6,10", "--workcell",
                       std::string(ASMPLAN_DATA_DIR) + "/workcells/motor_drive.json", "--out", out, "--date", "2026/01/01 00:00"}).code,
                  exit_ok);
    }
    EXPECT_NE(job_name_for("cnt100000"), job_name_for("cnt1000000"));
    for (const std::string name : {"cnt100000", "cnt1000000"}) {
        const CliResult check = run({"program", "--check", dir.path("shared") + "/" + job_name_for(name) + ".JBI"});
        EXPECT_EQ(check.code, exit_ok) << check.err;
    }
}

TEST(Hardening, CheckReadsTheWholeJobSet) {
    Scratch dir;
    const std::string jobs = dir.path("jobs");
    ASSERT_EQ(run({"program", testing::product_path("motor_drive"), "--sequence", "1,2,3,5,7,8,11,4,9,12,6,10", "--out", jobs,
                   "--date", "2026/01/01 00:00"}).code,
              exit_ok);
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(jobs)) files += e.path().extension() == ".JBI";
    const CliResult all = run({"program", "--check", jobs + "/MOTOR.JBI"});
    ASSERT_EQ(all.code, exit_ok) << all.err;
    EXPECT_EQ(static_cast<std::size_t>(std::count(all.out.begin(), all.out.end(), '\n')), files) << all.out;
    // A called job that is missing, or a job not named as its file, is an error naming it.
    const std::string fasten = routine_job_name("MOTOR", routine::close_gripper);
    fs::rename(jobs + "/" + fasten + ".JBI", dir.path(fasten + ".JBI"));
    expect_bad_input(run({"program", "--check", jobs + "/MOTOR.JBI"}), {"calls job " + fasten, "is not beside it"});
    fs::rename(dir.path(fasten + ".JBI"), jobs + "/" + fasten + ".JBI");
    fs::copy_file(jobs + "/MOTOR.JBI", jobs + "/OTHER.JBI");
    expect_bad_input(run({"program", "--check", jobs + "/OTHER.JBI"}), {"//NAME MOTOR differs from the file's name OTHER"});
}

// --- 3. crashes in the JSON readers ---------------------------------------------------------

TEST(Hardening, NumbersBeyondDoubleRangeAreParseErrors) {
    Scratch dir;
    const std::string product = dir.write("p.json", R"({"parts": [{"id": 1, "count": 1e400}], "precedence": [[0]]})");
    expect_bad_input(run({"check", product}), {product, "malformed JSON", "1e400"});
    json cell = bundled_cell();
    cell["speeds"]["v_mm_s"] = 1;
    std::string text = cell.dump();
    text.replace(text.find("\"v_mm_s\":1"), 10, "\"v_mm_s\":1e400");
    const std::string workcell = dir.write("cell.json", text);
    expect_bad_input(run({"plan", testing::product_path("motor_drive"), "--workcell", workcell}), {workcell, "malformed JSON"});
}

TEST(Hardening, WrongTypesInAWorkcellOrCatalogueNameTheField) {
    Scratch dir;
    json cell = bundled_cell();
    cell["robot"]["model"] = 5;
    const std::string workcell = dir.write("cell.json", cell.dump());
    expect_bad_input(run({"taskplan", testing::product_path("motor_drive"), "--sequence", "1,2,3,5,7,8,11,4,9,12,6,10", "--workcell", workcell}),
                     {workcell, "robot.model", "expected a string"});
    const std::string catalogue =
        dir.write("catalogue.json", R"({"resources": [{"name": "g", "kind": 5, "type": "2-finger parallel gripper"}]})");
    expect_bad_input(run({"select-tools", testing::product_path("punching_machine"), "--catalogue", catalogue}),
                     {catalogue, "resources[0].kind", "expected a string"});
    const std::string plan = dir.write("plan.json", R"({"sequence": [1, "two"]})");
    expect_bad_input(run({"taskplan", testing::product_path("motor_drive"), "--plan", plan}), {plan, "sequence"});
}

TEST(Hardening, ACompareFileWithWrongTypesNamesTheField) {
    Scratch dir;
    const std::string product = testing::product_path("punching_machine");
    const CliResult cmp = run({"compare", product, "--algos", "cs", "--runs", "2", "--max-evaluations", "200", "--history", "--json"});
    ASSERT_EQ(cmp.code, exit_ok);
    json doc = json::parse(cmp.out);
    const std::string good = dir.write("good.json", doc.dump());
    EXPECT_EQ(run({"report", product, "--compare", good, "--out", dir.path("good.html")}).code, exit_ok);
    json bad_summary = doc;
    bad_summary["summaries"][0]["best_value"] = "high";
    const std::string a = dir.write("a.json", bad_summary.dump());
    expect_bad_input(run({"report", product, "--compare", a, "--out", dir.path("a.html")}), {a, "summaries[0].best_value", "expected a number"});
    json bad_history = doc;
    bad_history["runs"][0]["history"][0]["best_cost"] = json::array();
    const std::string b = dir.write("b.json", bad_history.dump());
    expect_bad_input(run({"report", product, "--compare", b, "--out", dir.path("b.html")}), {b, "runs[0].history[0].best_cost"});
    json bad_algorithm = doc;
    bad_algorithm["runs"][1]["algorithm"] = 7;
    const std::string c = dir.write("c.json", bad_algorithm.dump());
    expect_bad_input(run({"report", product, "--compare", c, "--out", dir.path("c.html")}), {c, "runs[1].algorithm"});
    EXPECT_FALSE(fs::exists(dir.path("a.html")) || fs::exists(dir.path("b.html")) || fs::exists(dir.path("c.html")));
}

// --- 4. stack overflows -----------------------------------------------------------------------

TEST(Hardening, DeeplyNestedJsonIsRefusedBeforeItIsBuilt) {
    Scratch dir;
    std::string deep = R"({"parts": [{"id": 1}], "precedence": [[0]], "provenance": )";
    deep += std::string(100000, '[') + std::string(100000, ']') + "}";
    const std::string product = dir.write("deep.json", deep);
    expect_bad_input(run({"check", product}), {product, "nested deeper than"});
}

// --- 5. hangs and unbounded memory ------------------------------------------------------------

TEST(Hardening, ReadsTakeRegularFilesOnly) {
    Scratch dir;
    expect_bad_input(run({"check", "/dev/zero"}), {"/dev/zero", "not a regular file"});
    const std::string fifo = dir.path("fifo.json");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    expect_bad_input(run({"check", fifo}), {fifo, "not a regular file"});
    // A precedence CSV that is a device is refused the same way.
    const std::string product = dir.write("p.json", R"({"parts": [{"id": 1}], "precedence": "/dev/zero"})");
    EXPECT_EQ(run({"check", product}).code, exit_bad_input);
}

TEST(Hardening, SizesAreCheckedBeforeAllocation) {
    Scratch dir;
    json many = {{"parts", json::array()}, {"precedence", "m.csv"}};
    for (int k = 1; k <= 100000; ++k) many["parts"].push_back({{"id", k}});
    const std::string product = dir.write("many.json", many.dump());
    expect_bad_input(run({"check", product}), {product, "parts", "100000 parts; at most 4096"});
    const std::string fasteners =
        dir.write("f.json", R"({"parts": [{"id": 1, "type": "fastener", "count": 1000000000}], "precedence": [[0]]})");
    expect_bad_input(run({"check", fasteners}), {fasteners, "parts[0].count", "must lie in [1, 10000]"});
}

// 64 parts where one needs a group of others before it and collides with each of them along its
// only direction. The old depth-first check met 2^31 dead ends in the second product and gave up
// undecided; greedy disassembly decides both exactly, names the parts that block each other, and
// every command says "no feasible sequence" with exit code 1.
TEST(Hardening, TheFeasibilityCheckAlwaysDecides) {
    Scratch dir;
    const int n = 64;
    auto dead_end_product = [&](int needy, int group) {
        json product = {{"name", "dead_ends"}, {"parts", json::array()}};
        std::vector<std::vector<int>> precedence(n, std::vector<int>(n, 0)), blocked(n, std::vector<int>(n, 0));
        for (int k = 0; k < n; ++k) product["parts"].push_back({{"id", k + 1}, {"directions", {"-z"}}});
        for (int j = 0; j < group; ++j) precedence[static_cast<std::size_t>(needy)][static_cast<std::size_t>(j)] = blocked[static_cast<std::size_t>(needy)][static_cast<std::size_t>(j)] = 1;
        product["precedence"] = precedence;
        product["interference"] = {{"-z", blocked}};
        return product;
    };
    for (const auto& [needy, group] : {std::pair{n - 1, n - 1}, std::pair{31, 31}}) {
        const std::string path = dir.write(fmt::format("dead_ends_{}.json", needy), dead_end_product(needy, group).dump());
        const CliResult check = run({"check", path});
        EXPECT_EQ(check.code, exit_no_plan) << check.out;
        // Part `needy` with the first of its predecessors that the deletion keeps.
        EXPECT_NE(check.out.find("no feasible sequence: parts"), std::string::npos) << check.out;
        EXPECT_NE(check.out.find(fmt::format("part {} collides along -z by", needy + 1)), std::string::npos) << check.out;
        const CliResult as_json = run({"check", path, "--json"});
        EXPECT_EQ(as_json.code, exit_no_plan);
        const json j = json::parse(as_json.out);
        EXPECT_FALSE(j["feasible"].get<bool>());
        ASSERT_EQ(j["blocking_core"].size(), 2u) << as_json.out;
        EXPECT_EQ(j["blocking_core"][1]["part"], needy + 1);
        std::string sequence;
        for (int k = 1; k <= n; ++k) sequence += (k > 1 ? "," : "") + std::to_string(k);
        const CliResult eval = run({"eval", path, "--sequence", sequence, "--objective", "lakshman"});
        EXPECT_EQ(eval.code, exit_no_plan) << eval.err;
        EXPECT_NE(eval.err.find("no feasible sequence"), std::string::npos) << eval.err;
        const CliResult solve = run({"solve", path, "--algo", "ga", "--time-limit", "5"});
        EXPECT_EQ(solve.code, exit_no_plan) << solve.err;
    }
}

TEST(Hardening, HugeAnglesInAWorkcellAreOutOfRange) {
    Scratch dir;
    json cell = bundled_cell();
    cell["safe_point"][5] = 1e17;
    const std::string workcell = dir.write("cell.json", cell.dump());
    expect_bad_input(run({"plan", testing::product_path("motor_drive"), "--workcell", workcell}), {workcell, "safe_point[5]", "out of range"});
}

// --- 6. outputs that replace what is at the path ---------------------------------------------

TEST(Hardening, NoOutputReplacesAnInputOfTheSameCommand) {
    Scratch dir;
    const std::string product = dir.write("p.json", file_text(testing::product_path("motor_drive")));
    const std::string before = file_text(product);
    expect_bad_input(run({"report", product, "--out", product}), {product, "input of this command"});
    EXPECT_EQ(file_text(product), before);
    const std::string db = dir.path("r.db");
    ASSERT_EQ(run({"db", "init", db}).code, exit_ok);
    ASSERT_EQ(run({"db", "import", db, product, "--add-tools"}).code, exit_ok);
    const std::string db_before = file_text(db);
    expect_bad_input(run({"db", "export", db, "motor_drive", "--out", db}), {db, "input of this command"});
    EXPECT_EQ(file_text(db), db_before);
}

TEST(Hardening, SymlinksFifosAndDevicesAreNotReplaced) {
    Scratch dir;
    const std::string target = dir.write("target.txt", "keep me");
    const std::string link = dir.path("link.html");
    fs::create_symlink(target, link);
    expect_bad_input(run({"report", testing::product_path("motor_drive"), "--out", link}), {link, "symbolic link"});
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(file_text(target), "keep me");
    const std::string fifo = dir.path("fifo.svg");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    expect_bad_input(run({"graph", testing::product_path("motor_drive"), "--out", fifo}), {fifo, "not a regular file"});
    EXPECT_TRUE(fs::is_fifo(fifo));
    expect_bad_input(run({"graph", testing::product_path("motor_drive"), "--out", "/dev/null"}), {"/dev/null", "not a regular file"});
}

TEST(Hardening, AJobSetIsWrittenWholeOrNotAtAll) {
    Scratch dir;
    // A new folder appears only complete, with no temporary files beside it.
    const std::string jobs = dir.path("jobs");
    ASSERT_EQ(run({"program", testing::product_path("motor_drive"), "--sequence", "1,2,3,5,7,8,11,4,9,12,6,10", "--out", jobs,
                   "--date", "2026/01/01 00:00"}).code,
              exit_ok);
    EXPECT_EQ(dir.names(), std::vector<std::string>{"jobs"});
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(jobs)) files += e.is_regular_file();
    EXPECT_GE(files, 2u);
    // Into an existing folder where one job cannot be written (a symlink sits at its name):
    // nothing of the set is written, the other files stay as they were.
    const std::string existing = dir.path("existing");
    fs::create_directories(existing);
    const std::string open_gripper = routine_job_name("MOTOR", routine::open_gripper) + ".JBI";
    const std::string init = routine_job_name("MOTOR", routine::init) + ".JBI";
    std::ofstream(existing + "/" + open_gripper) << "old";
    fs::create_symlink(dir.write("elsewhere", "x"), existing + "/" + init);
    const CliResult r = run({"program", testing::product_path("motor_drive"), "--sequence", "1,2,3,5,7,8,11,4,9,12,6,10", "--out", existing,
                       "--date", "2026/01/01 00:00"});
    expect_bad_input(r, {init, "symbolic link"});
    EXPECT_EQ(file_text(existing + "/" + open_gripper), "old");
    EXPECT_FALSE(fs::exists(existing + "/MOTOR.JBI"));
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(existing)) ++entries;
    EXPECT_EQ(entries, 2u) << "temporary files were left behind";
}

// Killed in the middle of a large write, by SIGTERM (the handler removes the temporary file)
// or by SIGKILL (the file has no name until it is complete): nothing is left.
TEST(Hardening, AnInterruptedWriteLeavesNothingBehind) {
    for (const int signal_number : {SIGTERM, SIGKILL}) {
        Scratch dir;
        const std::string out = dir.path("report.html");
        int ready[2];
        ASSERT_EQ(::pipe(ready), 0);
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            const std::string content(std::size_t{512} << 20, 'x');
            const char go = 1;
            if (::write(ready[1], &go, 1) != 1) ::_exit(3);
            try {
                write_text_file_atomic(out, content);
            } catch (...) {
                ::_exit(2);
            }
            ::_exit(0);
        }
        char go = 0;
        ASSERT_EQ(::read(ready[0], &go, 1), 1);
        ::usleep(30000);
        ::kill(child, signal_number);
        int status = 0;
        ::waitpid(child, &status, 0);
        ::close(ready[0]);
        ::close(ready[1]);
        if (!WIFSIGNALED(status)) GTEST_SKIP() << "the write finished before the signal";
        EXPECT_TRUE(dir.names().empty()) << "left behind: " << dir.names().front();
    }
}

// --- 7. database ----------------------------------------------------------------------------

TEST(Hardening, ReplacingAProductKeepsItsPlansAndWorkcellOrSaysWhatWouldBeLost) {
    Scratch dir;
    const std::string db = dir.path("plant.db");
    const std::string product = testing::product_path("motor_drive");
    ASSERT_EQ(run({"db", "init", db}).code, exit_ok);
    ASSERT_EQ(run({"db", "import", db, product, "--add-tools"}).code, exit_ok);
    ASSERT_EQ(run({"db", "import-workcell", db, "motor_drive", std::string(ASMPLAN_DATA_DIR) + "/workcells/motor_drive.json"}).code, exit_ok);
    ASSERT_EQ(run({"solve", "--db", db, "--product", "motor_drive", "--save"}).code, exit_ok);
    // The same parts, a new description: the plan and the workcell stay.
    json changed = json::parse(file_text(product));
    changed["description"] = "revised";
    const std::string revised = dir.write("motor_drive.json", changed.dump());
    ASSERT_EQ(run({"db", "import", db, revised, "--replace", "--add-tools"}).code, exit_ok);
    const json plans = json::parse(run({"db", "plans", db, "motor_drive", "--json"}).out);
    EXPECT_EQ(plans.size(), 1u);
    EXPECT_EQ(run({"plan", "--db", db, "--product", "motor_drive"}).code, exit_ok) << "the workcell was lost";
    // Fewer parts: the plan no longer fits, and replacing says so unless told to drop it.
    json smaller = changed;
    smaller["parts"].erase(smaller["parts"].end() - 1);
    auto shrink = [](json& m) {
        m.erase(m.end() - 1);
        for (auto& row : m) row.erase(row.end() - 1);
    };
    for (const char* key : {"precedence", "stability", "contact", "transition_cost"})
        if (smaller.contains(key) && smaller[key].is_array()) shrink(smaller[key]);
    if (smaller.contains("interference"))
        for (auto& [direction, m] : smaller["interference"].items()) shrink(m);
    const std::string eleven = dir.write("eleven.json", smaller.dump());
    const CliResult refused = run({"db", "import", db, eleven, "--replace", "--add-tools"});
    expect_bad_input(refused, {"would lose its 1 saved plan(s)", "--drop-plans"});
    EXPECT_EQ(json::parse(run({"db", "plans", db, "motor_drive", "--json"}).out).size(), 1u);
    ASSERT_EQ(run({"db", "import", db, eleven, "--replace", "--drop-plans", "--add-tools"}).code, exit_ok);
    EXPECT_TRUE(json::parse(run({"db", "plans", db, "motor_drive", "--json"}).out).empty());
}

TEST(Hardening, ReadingADatabaseNeedsNoWriteAccess) {
    Scratch dir;
    const std::string db = dir.path("plant.db");
    ASSERT_EQ(run({"db", "init", db}).code, exit_ok);
    ASSERT_EQ(run({"db", "import", db, testing::product_path("motor_drive"), "--add-tools"}).code, exit_ok);
    // Read-only for everyone: file modes bind other users; the immutable flag binds root too.
    fs::permissions(db, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    const std::string flag = "chattr +i '" + db + "' 2>/dev/null";
    const bool immutable = ::geteuid() != 0 || std::system(flag.c_str()) == 0;
    if (!immutable) GTEST_SKIP() << "running as root without chattr: the file cannot be made read-only";
    const std::string before = file_text(db);
    const CliResult list = run({"db", "list", db});
    const CliResult show = run({"check", "--db", db, "--product", "motor_drive"});
    const CliResult write = run({"db", "import-workcell", db, "motor_drive", std::string(ASMPLAN_DATA_DIR) + "/workcells/motor_drive.json"});
    if (::geteuid() == 0) EXPECT_EQ(std::system(("chattr -i '" + db + "'").c_str()), 0);
    EXPECT_EQ(file_text(db), before);
    EXPECT_EQ(write.code, exit_bad_input) << "a write to a read-only database succeeded";
    EXPECT_EQ(list.code, exit_ok) << list.err;
    EXPECT_NE(list.out.find("motor_drive"), std::string::npos);
    EXPECT_EQ(show.code, exit_ok) << show.err;
}

TEST(Hardening, BadSchemaVersionsNamesAndLookupsAreClearErrors) {
    Scratch dir;
    const std::string db = dir.path("plant.db");
    ASSERT_EQ(run({"db", "init", db}).code, exit_ok);
    {
        Database raw(db, Database::Mode::ReadWrite);
        raw.exec("PRAGMA user_version = -1");
    }
    expect_bad_input(run({"db", "list", db}), {db, "schema version -1"});
    {
        Database raw(db, Database::Mode::ReadWrite);
        raw.exec("PRAGMA user_version = 4");
    }
    // An empty name is refused by check, before the database sees it.
    json unnamed = json::parse(file_text(testing::product_path("motor_drive")));
    unnamed["name"] = "";
    const std::string path = dir.write("unnamed.json", unnamed.dump());
    expect_bad_input(run({"check", path}), {path, "name", "empty"});
    expect_bad_input(run({"db", "import", db, path, "--add-tools"}), {"name", "empty"});
    EXPECT_EQ(run({"db", "import", db, path, "--add-tools"}).err.find("CHECK constraint"), std::string::npos);
    // An unknown name lists a few products, not all of them.
    json one = json::parse(file_text(testing::product_path("motor_drive")));
    for (int k = 0; k < 30; ++k) {
        one["name"] = "product_" + std::to_string(k);
        ASSERT_EQ(run({"db", "import", db, dir.write("p.json", one.dump()), "--add-tools"}).code, exit_ok);
    }
    const CliResult unknown = run({"db", "show", db, "nope"});
    expect_bad_input(unknown, {"no product named 'nope'", "and 20 more"});
    EXPECT_LT(unknown.err.size(), 600u);
}

TEST(Hardening, AFullDiskIsSaidSoAndRolledBack) {
    Scratch dir;
    Database db(dir.path("full.db"), Database::Mode::Create);
    db.exec("CREATE TABLE t (x TEXT)");
    db.exec("PRAGMA max_page_count = 8");  // a disk with room for eight pages
    try {
        Transaction t(db);
        Statement insert = db.prepare("INSERT INTO t VALUES (?)");
        for (int k = 0; k < 1000; ++k) insert.bind(1, std::string(1000, 'x')).run();
        t.commit();
        ADD_FAILURE() << "eight pages held a megabyte";
    } catch (const DatabaseError& e) {
        EXPECT_NE(std::string(e.what()).find("the disk is full"), std::string::npos) << e.what();
    }
    Statement count = db.prepare("SELECT COUNT(*) FROM t");
    ASSERT_TRUE(count.step());
    EXPECT_EQ(count.integer(0), 0);
}

// --- 8. graph and shell ---------------------------------------------------------------------

TEST(Hardening, QuotesInPartNamesCannotInjectDot) {
    Scratch dir;
    json product = json::parse(file_text(testing::product_path("motor_drive")));
    product["parts"][0]["name"] = "a\" -> \"9\" [URL=\"javascript:alert(1)\"] \"\\";
    product["parts"][1]["name"] = "line\nbreak";
    const std::string path = dir.write("p.json", product.dump());
    const CliResult dot = run({"graph", path, "--format", "dot"});
    ASSERT_EQ(dot.code, exit_ok) << dot.err;
    const CliResult clean = run({"graph", testing::product_path("motor_drive"), "--format", "dot"});
    auto count = [](const std::string& text, const std::string& what) {
        std::size_t n = 0;
        for (auto k = text.find(what); k != std::string::npos; k = text.find(what, k + 1)) ++n;
        return n;
    };
    // The same edges and nodes as the product with plain names; the quote stays inside its string.
    EXPECT_EQ(count(dot.out, "->"), count(clean.out, "->") + 2);  // the two in the (escaped) label and tooltip
    EXPECT_EQ(count(dot.out, "\n  \""), count(clean.out, "\n  \""));
    EXPECT_NE(dot.out.find("a\\\" -> \\\"9\\\" [URL=\\\"javascript"), std::string::npos) << dot.out;
    if (std::system("command -v dot >/dev/null 2>&1") == 0) {
        const CliResult svg = run({"graph", path, "--format", "svg", "--layout", "graphviz"});
        ASSERT_EQ(svg.code, exit_ok) << svg.err;
        // Graphviz writes tooltips as <a xlink:title>; an injected URL would be an xlink:href.
        EXPECT_EQ(svg.out.find("xlink:href"), std::string::npos);
    }
}

TEST(Hardening, NoShellRunsGraphviz) {
    if (std::system("command -v dot >/dev/null 2>&1") != 0) GTEST_SKIP() << "graphviz is not installed";
    Scratch dir;
    const std::string marker = dir.path("ran");
    const std::string hostile = "$(touch " + marker + ")";
    const char* old = std::getenv("TMPDIR");
    const std::string saved = old ? old : "";
    ::setenv("TMPDIR", hostile.c_str(), 1);
    const CliResult r = run({"graph", testing::product_path("motor_drive"), "--format", "svg", "--layout", "graphviz"});
    if (old) ::setenv("TMPDIR", saved.c_str(), 1);
    else ::unsetenv("TMPDIR");
    EXPECT_EQ(r.code, exit_ok) << r.err;
    EXPECT_NE(r.out.find("<svg"), std::string::npos);
    EXPECT_FALSE(fs::exists(marker));
}

// --- 9. files outside the product's folder ---------------------------------------------------

TEST(Hardening, ReferencedFilesStayInTheProductFolder) {
    Scratch dir;
    fs::create_directories(dir.path("product"));
    std::ofstream(dir.path("outside.csv")) << "0\n";
    fs::create_symlink(dir.path("outside.csv"), dir.path("product/link.csv"));
    std::ofstream(dir.path("product/inside.csv")) << "0\n";
    for (const std::string reference : {std::string("/etc/passwd"), std::string("../outside.csv"), std::string("sub/../../outside.csv"),
                                        std::string("link.csv")}) {
        const std::string product =
            dir.write("product/p.json", json{{"parts", {{{"id", 1}}}}, {"precedence", reference}}.dump());
        const CliResult r = run({"check", product});
        expect_bad_input(r, {product, "precedence", "must lie in the product file's folder"});
        EXPECT_EQ(r.err.find("root:"), std::string::npos) << r.err;
    }
    const std::string ok = dir.write("product/ok.json", json{{"parts", {{{"id", 1}}}}, {"precedence", "inside.csv"}}.dump());
    EXPECT_EQ(run({"check", ok}).code, exit_ok);
    // A CSV that is not a matrix is quoted in a short, escaped excerpt only.
    std::ofstream(dir.path("product/text.csv")) << "root:x:0:0:root:/root:/bin/bash-and-a-long-tail-of-text\x1b[2J\n";
    const std::string text = dir.write("product/text.json", json{{"parts", {{{"id", 1}}}}, {"precedence", "text.csv"}}.dump());
    const CliResult r = run({"check", text});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_EQ(r.err.find("/bin/bash"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
}

// --- 10. silent integer wrap ----------------------------------------------------------------

TEST(Hardening, IntegersAreRangeChecked) {
    Scratch dir;
    json cell = bundled_cell();
    cell["gripper"]["open_signal"] = 4294967303LL;  // 2^32 + 7
    const std::string workcell = dir.write("signal.json", cell.dump());
    expect_bad_input(run({"plan", testing::product_path("motor_drive"), "--workcell", workcell}),
                     {workcell, "gripper.open_signal", "expected an integer in [1, 4096]"});
    json rack = bundled_cell();
    rack["rack"]["1abc"] = rack["rack"]["1"];
    const std::string rack_file = dir.write("rack.json", rack.dump());
    expect_bad_input(run({"plan", testing::product_path("motor_drive"), "--workcell", rack_file}), {rack_file, "rack.1abc", "not an id"});
    const std::string catalogue =
        dir.write("c.json", R"({"resources": [{"name": "g", "kind": "gripper", "fingers": 2, "preference": -9223372036854775808}]})");
    expect_bad_input(run({"select-tools", testing::product_path("punching_machine"), "--catalogue", catalogue}),
                     {catalogue, "resources[0].preference"});
    // A part id of 2^32 + 1 in a plan file is not part 1.
    const std::string plan = dir.write("plan.json", R"({"sequence": [4294967297, 2, 3, 5, 7, 8, 11, 4, 9, 12, 6, 10]})");
    expect_bad_input(run({"taskplan", testing::product_path("motor_drive"), "--plan", plan}), {plan, "sequence[0]", "[1, 4096]"});
    expect_bad_input(run({"eval", testing::product_path("motor_drive"), "--sequence", "4294967297,2,3"}), {"--sequence", "4294967297"});
}

// --- 11. numbers and options ---------------------------------------------------------------

TEST(Hardening, NumbersOnTheCommandLineAreFiniteAndInRange) {
    const std::string product = testing::product_path("punching_machine");
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"--time-limit", "nan"}, "--time-limit"},
        {{"--time-limit", "inf"}, "--time-limit"},
        {{"--algo", "ga", "-p", "crossover_rate=nan"}, "`ga.crossover_rate` must be a finite number"},
        {{"--max-evaluations", "-1"}, "--max-evaluations"},
        {{"--max-iterations", "-5"}, "--max-iterations"},
        {{"--seed", "18446744073709551616"}, "--seed"},
        {{"--objective", "weighted:direction=1e308,tool=1e308"}, "must lie in [0, 1e+06]"},
        {{"--select-tools", "--mu", "nan"}, "--mu"},
    };
    for (const auto& [options, message] : cases) {
        std::vector<std::string> args{"solve", product};
        args.insert(args.end(), options.begin(), options.end());
        const CliResult r = run(args);
        expect_bad_input(r, {message});
        EXPECT_LT(r.err.size(), 400u) << "a range message spelled out a huge number: " << r.err;
    }
    const CliResult sweep = run({"compare", product, "--algos", "cs", "--runs", "1", "--sweep", "p_w=0.1,nan"});
    expect_bad_input(sweep, {"cs.p_w"});
    // The largest seed is a seed, not an error.
    EXPECT_EQ(run({"solve", product, "--algo", "random", "--seed", "18446744073709551615", "--max-evaluations", "10"}).code, exit_ok);
}

TEST(Hardening, ARunStoppedBeforeItsFirstFeasibleSequenceIsStoppedNotInfeasible) {
    const CliResult r = run({"solve", testing::product_path("punching_machine"), "--algo", "ga", "--param", "feasible_space=0",
                             "--time-limit", "1e-9"});
    EXPECT_EQ(r.code, exit_no_plan);
    EXPECT_NE(r.out.find("status: stopped"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("infeasible"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace asmplan
