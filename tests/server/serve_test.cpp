// SPDX-License-Identifier: Apache-2.0
// `asmplan serve` as a user meets it: the real program started on a copy of the bundled
// database on a free port of 127.0.0.1, driven through its JSON API and in headless Chromium,
// then stopped with SIGTERM. Bad requests get a 4xx with a message; a solve runs as a job and is
// saved as a plan; saved plans open as reports and side by side.
#include <gtest/gtest.h>

#include <httplib.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "../support/cli_run.hpp"
#include "../support/devtools.hpp"
#include "../support/paths.hpp"
#include "../support/serve_process.hpp"
#include "../support/binary_dir.hpp"
#include "server/server.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class Serve : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new testing::ScratchDir("asmplan_serve");
        db_ = dir_->path("plant.db");
        fs::copy_file(testing::binary_dir() + "/asmplan.db", db_);
        server_ = new testing::ServeProcess;
        ASSERT_TRUE(
            server_->start({"--db", db_, "--port", "0", "--max-jobs", "1", "--max-seconds", "10"}, dir_->path("serve.log")))
            << testing::file_text(dir_->path("serve.log"));
        pid_ = server_->pid;
        host_ = server_->host;
        port_ = server_->port;
        url_ = fmt::format("http://{}:{}/", host_, port_);
    }
    static void TearDownTestSuite() {
        if (pid_ < 0) server_->pid = -1;  // StopsCleanlyOnSigterm reaped it
        delete server_;
        delete dir_;
    }
    static httplib::Client client() {
        httplib::Client c(host_, port_);
        c.set_read_timeout(30, 0);
        return c;
    }
    // Posts a solve and waits for its job to end; returns the job's last state.
    static json solve(const json& request) {
        auto c = client();
        auto started = c.Post("/api/solve", request.dump(), "application/json");
        EXPECT_TRUE(started);
        if (!started) return {};
        EXPECT_EQ(started->status, 202) << started->body;
        const std::string job = std::to_string(json::parse(started->body)["job"].get<int>());
        for (int k = 0; k < 600; ++k) {
            auto r = c.Get("/api/jobs/" + job);
            const json j = json::parse(r->body);
            if (j["status"] != "running") return j;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        ADD_FAILURE() << "job " << job << " never ended";
        return {};
    }
    static void expect_error(const httplib::Result& r, int status, const std::string& message) {
        ASSERT_TRUE(r);
        EXPECT_EQ(r->status, status) << r->body;
        const json j = json::parse(r->body, nullptr, false);
        ASSERT_TRUE(j.is_object()) << r->body;
        EXPECT_NE(j.value("error", std::string()).find(message), std::string::npos) << r->body;
    }
    static inline testing::ScratchDir* dir_ = nullptr;
    static inline std::string db_, url_, host_;
    static inline int port_ = 0;
    static inline pid_t pid_ = -1;
    static inline testing::ServeProcess* server_ = nullptr;
};

TEST_F(Serve, ListensOnLoopbackAndListsTheDatabase) {
    EXPECT_EQ(url_.rfind("http://127.0.0.1:", 0), 0u) << url_;
    auto c = client();
    auto r = c.Get("/api/products");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
    std::set<std::string> names;
    for (const auto& p : json::parse(r->body)) names.insert(p["name"]);
    for (const char* p : {"motor_drive", "punching_machine", "rocker_arm", "wall_rack"}) EXPECT_TRUE(names.count(p)) << p;
    r = c.Get("/");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
    EXPECT_NE(r->body.find("<progress id=\"progress\""), std::string::npos);
}

TEST_F(Serve, BadRequestsGetA4xxWithAMessage) {
    auto c = client();
    expect_error(c.Post("/api/solve", R"({"product": "nope"})", "application/json"), 404, "no product named 'nope'");
    expect_error(c.Post("/api/solve", R"({"product": "motor_drive", "algorithm": "zzz"})", "application/json"), 400,
                 "unknown algorithm 'zzz' (algorithms: exact");
    expect_error(c.Post("/api/solve", R"({"product": "motor_drive", "seconds": 1e9})", "application/json"), 400,
                 "'seconds' must be a number in [0.01, 10]");
    expect_error(c.Post("/api/solve", R"({"product": "motor_drive", "objective": "nosuch"})", "application/json"), 400, "nosuch");
    expect_error(c.Post("/api/solve", R"({"product": "motor_drive", "colour": 1})", "application/json"), 400, "unknown field 'colour'");
    expect_error(c.Post("/api/solve", "{not json", "application/json"), 400, "must be a JSON object");
    expect_error(c.Post("/api/solve", R"({"algorithm": "ga"})", "application/json"), 400, "'product' is required");
    expect_error(c.Get("/api/jobs/987654"), 404, "no job 987654");
    expect_error(c.Get("/report?product=motor_drive"), 400, "'product' and 'plan' are required");
    expect_error(c.Get("/report?product=motor_drive&plan=12x"), 400, "'12x' is not a plan id");
    expect_error(c.Get("/report?product=motor_drive&plan=999999"), 404, "no saved plan 999999");
    expect_error(c.Get("/api/plans?product=%3Cscript%3E"), 404, "no product named '<script>'");
    expect_error(c.Get("/no/such/page"), 404, "no such page: GET /no/such/page");
    // A body over the limit is refused before it is read whole.
    expect_error(c.Post("/api/solve", std::string(100000, ' '), "application/json"), 413, "larger than 64 KiB");
}

// Each status says what it is: a known path asked with another method is 405 naming the
// methods it takes, an overlong request line 414; and every request is logged on stderr.
TEST_F(Serve, StatusCodesSayWhatIsWrongAndEveryRequestIsLogged) {
    auto c = client();
    const auto wrong_method = c.Get("/api/solve");
    expect_error(wrong_method, 405, "/api/solve takes POST, not GET");
    EXPECT_EQ(wrong_method->get_header_value("Allow"), "POST");
    const auto post_to_page = c.Post("/api/products", "{}", "application/json");
    expect_error(post_to_page, 405, "takes GET, HEAD");
    expect_error(c.Get("/api/" + std::string(20000, 'a')), 414, "request line is longer");
    expect_error(c.Get("/no/such/page"), 404, "no such page: GET /no/such/page");
    c.Get("/api/algorithms");
    // The server logs a request after answering it: the line may come a moment later.
    std::string log;
    for (int k = 0; k < 250; ++k) {  // up to 5 s, for the sanitizer build
        log = testing::file_text(dir_->path("serve.log"));
        if (log.find("\"GET /api/algorithms\" 200") != std::string::npos) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_NE(log.find("\"GET /api/algorithms\" 200"), std::string::npos) << log;
    EXPECT_NE(log.find("\"GET /api/solve\" 405"), std::string::npos) << log;
}

// The same request twice is one saved plan; a saved plan can be deleted, once.
TEST_F(Serve, SavedPlansAreNotDuplicatedAndCanBeDeleted) {
    const json request{{"product", "wall_rack"}, {"algorithm", "exact"}};
    const json first = solve(request);
    const json second = solve(request);
    ASSERT_EQ(first["status"], "done") << first.dump();
    ASSERT_GT(first["plan"].get<int>(), 0);
    EXPECT_EQ(second["plan"], first["plan"]);
    auto c = client();
    const std::string id = std::to_string(first["plan"].get<int>());
    const auto count = [&] {
        int n = 0;
        for (const json& p : json::parse(c.Get("/api/plans?product=wall_rack")->body)) n += p["id"] == first["plan"];
        return n;
    };
    EXPECT_EQ(count(), 1);
    expect_error(c.Delete("/api/plans/" + id + "?product=wall_rack", "", "text/plain"), 415, "application/json");
    const auto deleted = c.Delete("/api/plans/" + id + "?product=wall_rack", "", "application/json");
    ASSERT_TRUE(deleted);
    EXPECT_EQ(deleted->status, 200) << deleted->body;
    EXPECT_EQ(count(), 0);
    expect_error(c.Delete("/api/plans/" + id + "?product=wall_rack", "", "application/json"), 404, "no saved plan " + id);
    expect_error(c.Get("/api/plans/" + id), 405, "takes DELETE");
}

// A finished job's elapsed time is what it took; it does not keep growing.
TEST_F(Serve, AFinishedJobsTimeStaysWhatItTook) {
    const json done = solve({{"product", "motor_drive"}, {"algorithm", "exact"}});
    ASSERT_EQ(done["status"], "done") << done.dump();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    auto c = client();
    const json later = json::parse(c.Get("/api/jobs/" + std::to_string(done["job"].get<int>()))->body);
    EXPECT_EQ(later["elapsed"], done["elapsed"]);
}

// No other site can use the server: a foreign Host (a DNS-rebinding page) is refused, a write
// must be JSON and may not come from another origin, and every answer forbids framing by others.
TEST_F(Serve, OtherSitesCannotUseTheServer) {
    auto c = client();
    const std::string port = std::to_string(port_);
    expect_error(c.Get("/api/products", httplib::Headers{{"Host", "rebound.example:" + port}}), 421, "answers only to");
    expect_error(c.Post("/api/solve", httplib::Headers{{"Origin", "http://evil.example"}}, R"({"product": "motor_drive"})",
                        "application/json"),
                 403, "another site");
    expect_error(c.Post("/api/solve", R"({"product": "motor_drive"})", "text/plain"), 415, "application/json");
    const auto page = c.Get("/");
    ASSERT_TRUE(page);
    EXPECT_EQ(page->get_header_value("X-Frame-Options"), "SAMEORIGIN");
    EXPECT_NE(page->get_header_value("Content-Security-Policy").find("frame-ancestors 'self'"), std::string::npos);
    EXPECT_EQ(page->get_header_value("X-Content-Type-Options"), "nosniff");
    // The page's own writes pass: its origin, JSON.
    expect_error(c.Post("/api/solve", httplib::Headers{{"Origin", "http://" + host_ + ":" + port}}, R"({"product": "nope"})",
                        "application/json"),
                 404, "no product named 'nope'");
}

// A chunked body, or one without a length, escaped httplib's 64 KiB limit (200 MB were read
// whole). Each is refused with 411 before a byte of its body is read: the answer comes while
// the body is still unsent.
TEST_F(Serve, AChunkedOrUnmeasuredBodyIsRefusedUnread) {
    for (const std::string& framing : {std::string("Transfer-Encoding: chunked\r\n"), std::string()}) {
        const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
        ASSERT_GE(fd, 0);
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_port = htons(static_cast<std::uint16_t>(port_));
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
        const std::string head = fmt::format(
            "POST /api/solve HTTP/1.1\r\nHost: 127.0.0.1:{}\r\nContent-Type: application/json\r\n{}\r\n", port_, framing);
        ASSERT_EQ(::send(fd, head.data(), head.size(), MSG_NOSIGNAL), static_cast<ssize_t>(head.size()));
        pollfd p{fd, POLLIN, 0};
        ASSERT_EQ(::poll(&p, 1, 10000), 1) << "no answer while the body was still to come: " << framing;
        // The whole answer: the server closes the connection after it.
        std::string answer;
        char buffer[4096];
        for (ssize_t n; ::poll(&p, 1, 10000) == 1 && (n = ::recv(fd, buffer, sizeof buffer, 0)) > 0;)
            answer.append(buffer, static_cast<std::size_t>(n));
        ::close(fd);
        EXPECT_EQ(answer.rfind("HTTP/1.1 411", 0), 0u) << answer;
        EXPECT_NE(answer.find("must come with a Content-Length"), std::string::npos) << answer;
    }
}

TEST_F(Serve, ASolveIsAJobSavedAsAPlanWithItsReport) {
    const json done = solve({{"product", "motor_drive"}, {"algorithm", "exact"}, {"objective", "lakshman"}});
    ASSERT_EQ(done["status"], "done") << done.dump();
    // The value the command line's exact solver proves for the same product.
    const testing::CliResult cli = testing::run({"solve", testing::product_path("motor_drive"), "--objective", "lakshman", "--json"});
    ASSERT_EQ(cli.code, 0) << cli.err;
    EXPECT_DOUBLE_EQ(done["result"]["value"].get<double>(), json::parse(cli.out)["value"].get<double>());
    EXPECT_EQ(done["result"]["status"], "optimal");
    EXPECT_EQ(done["progress"], 1.0);
    const int plan = done["plan"];
    ASSERT_GT(plan, 0);
    auto c = client();
    const json plans = json::parse(c.Get("/api/plans?product=motor_drive")->body);
    bool listed = false;
    for (const auto& p : plans) listed = listed || (p["id"] == plan && p["algorithm"] == "exact");
    EXPECT_TRUE(listed) << plans.dump();
    auto report = c.Get("/report?product=motor_drive&plan=" + std::to_string(plan));
    ASSERT_TRUE(report);
    EXPECT_EQ(report->status, 200);
    EXPECT_EQ(std::count(report->body.begin(), report->body.end(), '\n') > 10, true);
    EXPECT_NE(report->body.find("class=\"gantt-bar\""), std::string::npos);  // the bundled workcell's cycle
    // A second plan, by another algorithm, side by side with the first.
    const json second = solve({{"product", "motor_drive"}, {"algorithm", "ga"}, {"seconds", 0.3}, {"seed", 7}});
    ASSERT_EQ(second["status"], "done") << second.dump();
    auto side = c.Get("/compare?product=motor_drive&plans=" + std::to_string(plan) + "," + std::to_string(second["plan"].get<int>()));
    ASSERT_TRUE(side);
    EXPECT_EQ(side->status, 200) << side->body;
    EXPECT_NE(side->body.find("data-plan=\"" + std::to_string(plan) + "\""), std::string::npos);
    EXPECT_NE(side->body.find("id=\"timeline-" + std::to_string(second["plan"].get<int>()) + "\""), std::string::npos);
    EXPECT_NE(side->body.find("<td>ga</td>"), std::string::npos);
    // Each plan's cycle time in the product's cell: what `program` reports for its sequence.
    const std::regex cycle_cell("<td class=\"cycle\">([0-9.]+)</td>");
    std::vector<double> shown;
    for (std::sregex_iterator it(side->body.begin(), side->body.end(), cycle_cell), end; it != end; ++it)
        shown.push_back(std::stod((*it)[1]));
    ASSERT_EQ(shown.size(), 2u) << side->body.substr(0, 3000);
    const std::vector<json> sequences{done["result"]["sequence"], second["result"]["sequence"]};
    for (std::size_t k = 0; k < 2; ++k) {
        std::string ids;
        for (const auto& id : sequences[k]) ids += (ids.empty() ? "" : ",") + std::to_string(id.get<int>());
        const testing::CliResult program = testing::run({"program", testing::product_path("motor_drive"), "--sequence", ids,
                                                         "--out", dir_->path("program" + std::to_string(k)), "--json"});
        ASSERT_EQ(program.code, 0) << program.err;
        EXPECT_NEAR(shown[k], json::parse(program.out)["total_seconds"].get<double>(), 0.005) << ids;
    }
    // A tool has one colour in both timelines, and two tools never share one.
    std::map<std::string, std::set<std::string>> colours_of_tool;
    std::map<std::string, std::set<std::string>> tools_of_colour;
    const std::regex legend_entry("<g class=\"legend-entry\" data-tool=\"([^\"]*)\"><rect [^>]*fill=\"(#[0-9a-f]{6})\"");
    int timelines = 0;
    for (auto at = side->body.find("<svg "); at != std::string::npos; at = side->body.find("<svg ", at + 1)) {
        const std::string svg = side->body.substr(at, side->body.find("</svg>", at) - at);
        if (svg.find("id=\"timeline-") == std::string::npos) continue;
        ++timelines;
        for (std::sregex_iterator it(svg.begin(), svg.end(), legend_entry), end; it != end; ++it) {
            colours_of_tool[(*it)[1]].insert((*it)[2]);
            tools_of_colour[(*it)[2]].insert((*it)[1]);
        }
    }
    EXPECT_EQ(timelines, 2);
    EXPECT_GE(colours_of_tool.size(), 2u) << "motor_drive uses several tools";
    for (const auto& [tool, colours] : colours_of_tool) EXPECT_EQ(colours.size(), 1u) << tool;
    for (const auto& [colour, tools] : tools_of_colour) EXPECT_EQ(tools.size(), 1u) << colour;
}

// A link fills in the form but starts nothing (a GET that any site can make a browser send must
// not run a solve); pressing Run does: the progress bar ends full and the result says which plan
// it was saved as.
TEST_F(Serve, ABrowserRunsASolveWithTheProgressBarAndSeesTheResult) {
    ASSERT_EQ(std::system("command -v chromium > /dev/null 2>&1"), 0) << "chromium is not installed";
    const std::string page = url_ + "?product=wall_rack&algorithm=ga&objective=lakshman&seconds=0.5&seed=3&run=1";
    auto solves_logged = [&] {
        const std::string log = testing::file_text(dir_->path("serve.log"));
        std::size_t n = 0;
        for (auto at = log.find("\"POST /api/solve\""); at != std::string::npos; at = log.find("\"POST /api/solve\"", at + 1))
            ++n;
        return n;
    };
    const std::size_t solves_before = solves_logged();
    testing::DevToolsBrowser browser(dir_->path("run-profile"), dir_->path("run.log"));
    const std::string session = browser.open_page(1400, 1000);
    ASSERT_TRUE(
        browser.navigate_until(session, page, "document.getElementById('progress-text').textContent.includes('press Run')"))
        << testing::file_text(dir_->path("run.log"));
    EXPECT_EQ(browser.evaluate(session, "document.getElementById('product').value"), "wall_rack");
    EXPECT_EQ(browser.evaluate(session, "document.getElementById('seconds').value"), "0.5");
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    EXPECT_EQ(browser.evaluate(session, "document.getElementById('result').dataset.status"), "idle")
        << "the link started a solve";
    EXPECT_EQ(solves_logged(), solves_before) << "the server was asked for no solve";
    browser.evaluate(session, "document.getElementById('run').click()");
    ASSERT_TRUE(browser.wait_until(session,
                                   "document.getElementById('result').dataset.status !== 'running' && "
                                   "document.getElementById('result').dataset.status !== 'idle'",
                                   60))
        << browser
               .evaluate(
                   session,
                   "document.getElementById('result').dataset.status + ' | ' + document.getElementById('error').textContent + ' "
                   "| ' + document.getElementById('progress-text').textContent")
               .dump()
        << testing::file_text(dir_->path("serve.log")).substr(0, 3000);
    EXPECT_EQ(browser.evaluate(session, "document.getElementById('result').dataset.status"), "done")
        << browser.evaluate(session, "document.getElementById('error').textContent").dump();
    EXPECT_NE(
        browser.evaluate(session, "document.getElementById('result').textContent").get<std::string>().find("(saved as plan "),
        std::string::npos);
    EXPECT_EQ(browser.evaluate(session, "document.getElementById('progress').value"), 1) << "the bar ends full";
    EXPECT_EQ(testing::file_text(dir_->path("run.log")).find("Uncaught"), std::string::npos)
        << testing::file_text(dir_->path("run.log"));
    const std::string flags =
        "--headless --no-sandbox --disable-gpu --disable-dev-shm-usage --hide-scrollbars "
        "--virtual-time-budget=5000 --user-data-dir='" +
        dir_->path("profile") + "'";
    const std::string png = dir_->path("serve.png");
    std::system(("timeout 120 chromium " + flags + " --window-size=1400,1000 --screenshot='" + png + "' '" + page + "' > /dev/null 2>&1").c_str());
    ASSERT_TRUE(fs::exists(png));
    EXPECT_GT(fs::file_size(png), 10000u);
    fs::copy_file(png, fs::path(testing::binary_dir()) / "serve.png", fs::copy_options::overwrite_existing);
}

// What of a laid-out document lies beyond its width: every visible element whose box crosses
// the left or right edge, except inside a box that scrolls or clips it (that box is checked
// itself), and the document's scroll width.
const char* layout_probe = R"JS(
(function (doc) {
  const win = doc.defaultView, width = doc.documentElement.clientWidth;
  function clipped(e) {
    for (let a = e.parentElement; a && a !== doc.body; a = a.parentElement) {
      if (a.namespaceURI === 'http://www.w3.org/2000/svg') return true;
      const o = win.getComputedStyle(a).overflowX;
      if (o === 'auto' || o === 'scroll' || o === 'hidden') return true;
    }
    return false;
  }
  const outside = [];
  for (const e of doc.body.querySelectorAll('*')) {
    const r = e.getBoundingClientRect();
    if (r.width === 0 && r.height === 0) continue;
    const style = win.getComputedStyle(e);
    if (style.display === 'none' || style.visibility === 'hidden' || clipped(e)) continue;
    if (r.right > width + 1 || r.left < -1)
      outside.push(e.tagName.toLowerCase() + (e.id ? '#' + e.id : '') + ' ' + Math.round(r.left) + '..' + Math.round(r.right));
  }
  const box = (id) => { const e = doc.getElementById(id); if (!e) return null; const r = e.getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom]; };
  return {width: width, scroll_width: doc.documentElement.scrollWidth, outside: outside.slice(0, 20), plans: box('plans'), view: box('view'),
          run: box('run')};
})
)JS";

// The page as a phone (360 px) and a desktop (1400 px) show it, asked through the DevTools
// protocol: nothing reaches beyond the screen's width, the Run button and the plans are on screen;
// on the phone the report comes below the plans, on the desktop beside them; the report and the
// comparison the frame shows fit their frame too.
TEST_F(Serve, ThePageFitsA360PxPhoneAndA1400PxScreen) {
    ASSERT_EQ(std::system("command -v chromium > /dev/null 2>&1"), 0) << "chromium is not installed";
    const json first = solve({{"product", "motor_drive"}, {"algorithm", "ga"}, {"seconds", 0.2}, {"seed", 11}});
    const json second = solve({{"product", "motor_drive"}, {"algorithm", "sa"}, {"seconds", 0.2}, {"seed", 12}});
    ASSERT_EQ(first["status"], "done");
    ASSERT_EQ(second["status"], "done");
    testing::DevToolsBrowser browser(dir_->path("devtools-profile"), dir_->path("devtools.log"));
    for (const int width : {360, 1400}) {
        SCOPED_TRACE(fmt::format("{} px", width));
        const std::string session = browser.open_page(width, 800);
        ASSERT_TRUE(browser.navigate_until(session, url_ + "?product=motor_drive",
                                           "document.querySelectorAll('#plans tbody tr').length >= 2"))
            << testing::file_text(dir_->path("devtools.log"));
        const json page = browser.evaluate(session, std::string(layout_probe) + "(document)");
        EXPECT_EQ(page["width"], width) << page.dump();
        EXPECT_LE(page["scroll_width"].get<int>(), width) << page.dump();
        EXPECT_TRUE(page["outside"].empty()) << page.dump();
        EXPECT_LE(page["run"][2].get<double>(), width) << "the Run button is on screen";
        const auto& plans = page["plans"];
        const auto& view = page["view"];
        if (width < 600)
            EXPECT_GE(view[1].get<double>(), plans[3].get<double>()) << "the report below the plans: " << page.dump();
        else EXPECT_GE(view[0].get<double>(), plans[2].get<double>()) << "the report beside the plans: " << page.dump();
        // The report of a plan, and the comparison of two, in the frame.
        const std::string frame = "document.getElementById('view').contentDocument";
        browser.evaluate(session, "document.querySelector('#plans tbody tr button').click()");
        ASSERT_TRUE(browser.wait_until(session, frame + ".querySelector('footer.origin') !== null"));
        const json report = browser.evaluate(session, std::string(layout_probe) + "(" + frame + ")");
        EXPECT_LE(report["scroll_width"].get<int>(), report["width"].get<int>()) << report.dump();
        EXPECT_TRUE(report["outside"].empty()) << report.dump();
        browser.evaluate(session,
                         "document.querySelectorAll('#plans tbody input').forEach((c, k) => { c.checked = k < 2; }), "
                         "document.getElementById('compare').click()");
        ASSERT_TRUE(browser.wait_until(session, frame + ".getElementById('comparison') !== null"));
        const json comparison = browser.evaluate(session, std::string(layout_probe) + "(" + frame + ")");
        EXPECT_LE(comparison["scroll_width"].get<int>(), comparison["width"].get<int>()) << comparison.dump();
        EXPECT_TRUE(comparison["outside"].empty()) << comparison.dump();
    }
}

// The server's process as the kernel counts it: threads, mappings, address space, resident memory.
struct ProcessFigures {
    long threads = 0, mappings = 0, size_kib = 0, resident_kib = 0;
};
ProcessFigures process_figures(pid_t pid) {
    ProcessFigures f;
    std::istringstream status(testing::file_text(fmt::format("/proc/{}/status", pid)));
    for (std::string line; std::getline(status, line);) {
        std::istringstream fields(line);
        std::string key;
        long value = 0;
        fields >> key >> value;
        if (key == "Threads:") f.threads = value;
        if (key == "VmSize:") f.size_kib = value;
        if (key == "VmRSS:") f.resident_kib = value;
    }
    const std::string maps = testing::file_text(fmt::format("/proc/{}/maps", pid));
    f.mappings = static_cast<long>(std::count(maps.begin(), maps.end(), '\n'));
    return f;
}

// Issue 31, item 2: a server that runs for long holds a bounded number of threads, mappings and
// results. 2,000 solves one after another: finished jobs' threads are joined, only the newest
// finished jobs are kept (an older one is 404 saying so), and the figures after the last solve
// are those after the 200th (a thread left unjoined keeps its 8 MiB stack mapped: 2,000 of them
// would add gigabytes of address space and thousands of mappings).
TEST_F(Serve, TwoThousandSolvesLeaveThreadsAndMemoryBounded) {
    auto c = client();
    std::uint64_t first_job = 0;
    auto one = [&](int k) {
        auto started = c.Post("/api/solve", json{{"product", "motor_drive"}, {"algorithm", "exact"}, {"seed", k % 3}}.dump(),
                              "application/json");
        ASSERT_TRUE(started);
        ASSERT_EQ(started->status, 202) << started->body;
        const std::uint64_t job = json::parse(started->body)["job"].get<std::uint64_t>();
        if (first_job == 0) first_job = job;
        for (int tries = 0; tries < 20000; ++tries) {
            auto r = c.Get("/api/jobs/" + std::to_string(job));
            ASSERT_TRUE(r);
            if (json::parse(r->body)["status"] != "running") return;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        FAIL() << "job " << job << " never ended";
    };
    for (int k = 0; k < 200; ++k) ASSERT_NO_FATAL_FAILURE(one(k));
    const ProcessFigures before = process_figures(pid_);
    for (int k = 200; k < 2000; ++k) ASSERT_NO_FATAL_FAILURE(one(k));
    const ProcessFigures after = process_figures(pid_);
    std::cout << fmt::format(
        "after 200 and 2,000 solves: threads {} -> {}, mappings {} -> {}, VmSize {} -> {} KiB, VmRSS {} -> {} KiB\n",
        before.threads, after.threads, before.mappings, after.mappings, before.size_kib, after.size_kib, before.resident_kib,
        after.resident_kib);
    EXPECT_LE(after.threads, before.threads + 2);
    EXPECT_LE(after.mappings, before.mappings + 20);
    EXPECT_LE(after.size_kib, before.size_kib + 64 * 1024);
    EXPECT_LE(after.resident_kib, before.resident_kib + 32 * 1024);
    expect_error(c.Get("/api/jobs/" + std::to_string(first_job)), 404, "has ended and is forgotten");
    expect_error(c.Get("/api/jobs/999999999"), 404, "no job 999999999");
}

// Last (gtest runs a suite's tests in order): the server stops cleanly on SIGTERM.
// Issue 31, item 2: within a second, with 8 slow clients holding connections (cpp-httplib's
// pool of 4 was held by 4 of them, and SIGTERM then waited on it).
TEST_F(Serve, StopsCleanlyOnSigtermWithinASecondWhateverTheClientsDo) {
    ASSERT_GT(pid_, 0);
    std::vector<int> slow;
    for (int k = 0; k < 8; ++k) {
        slow.push_back(::socket(AF_INET, SOCK_STREAM, 0));
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_port = htons(static_cast<std::uint16_t>(port_));
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        ASSERT_EQ(::connect(slow.back(), reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
        const std::string part = fmt::format("GET /api/products HTTP/1.1\r\nHost: 127.0.0.1:{}\r\n", port_);
        ASSERT_EQ(::send(slow.back(), part.data(), part.size(), MSG_NOSIGNAL), static_cast<ssize_t>(part.size()));
    }
    // Normal requests are still answered, each within the issue's second.
    auto c = client();
    for (int k = 0; k < 10; ++k) {
        const auto asked = std::chrono::steady_clock::now();
        auto listed = c.Get("/api/products");
        ASSERT_TRUE(listed);
        EXPECT_EQ(listed->status, 200);
        EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count(), 1.0);
    }
    const auto signalled = std::chrono::steady_clock::now();
    ASSERT_EQ(::kill(pid_, SIGTERM), 0);
    int status = 0;
    pid_t ended = 0;
    for (int k = 0; k < 2000 && ended == 0; ++k) {
        ended = ::waitpid(pid_, &status, WNOHANG);
        if (ended == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
    for (int fd : slow) ::close(fd);
    ASSERT_EQ(ended, pid_) << "still running 10 s after SIGTERM";
    EXPECT_LT(took, 1.0) << "the issue's bound for a stop";
    pid_ = -1;
    EXPECT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    const std::string log = testing::file_text(dir_->path("serve.log"));
    EXPECT_NE(log.find("\nstopped\n"), std::string::npos) << log;
    // And the database it wrote is whole.
    const testing::CliResult plans = testing::run({"db", "plans", db_, "motor_drive"});
    EXPECT_EQ(plans.code, 0) << plans.err;
}

TEST(ServeCli, AnAddressBeyondLoopbackIsWarnedOf) {
    EXPECT_TRUE(loopback_host("127.0.0.1"));
    EXPECT_TRUE(loopback_host("::1"));
    EXPECT_TRUE(loopback_host("localhost"));
    EXPECT_FALSE(loopback_host("0.0.0.0"));
    EXPECT_FALSE(loopback_host("192.168.1.5"));
    // The warning comes before the server listens: a busy port makes the run end right after it.
    httplib::Server holder;
    const int port = holder.bind_to_any_port("0.0.0.0");
    ASSERT_GT(port, 0);
    const testing::CliResult r = testing::run(
        {"serve", "--db", testing::binary_dir() + "/asmplan.db", "--host", "0.0.0.0", "--port", std::to_string(port)});
    EXPECT_NE(r.err.find("warning: listening on 0.0.0.0"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("has the access token"), std::string::npos) << r.err;
}

TEST(ServeCli, AMissingDatabaseOrBusyPortIsAClearError) {
    testing::ScratchDir dir;
    const testing::CliResult r = testing::run({"serve", "--db", dir.path("none.db"), "--port", "0"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("none.db: no such database"), std::string::npos) << r.err;
    // A port that is taken.
    httplib::Server holder;
    const int port = holder.bind_to_any_port("127.0.0.1");
    ASSERT_GT(port, 0);
    const testing::CliResult busy =
        testing::run({"serve", "--db", testing::binary_dir() + "/asmplan.db", "--port", std::to_string(port)});
    EXPECT_EQ(busy.code, exit_bad_input);
    EXPECT_NE(busy.err.find("cannot listen on 127.0.0.1:" + std::to_string(port)), std::string::npos) << busy.err;
}

}  // namespace
}  // namespace asmplan
