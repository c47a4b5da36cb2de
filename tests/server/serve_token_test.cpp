// SPDX-License-Identifier: Apache-2.0
// serve's access token (issue 31, item 1): a server on an address beyond loopback makes one up
// and prints it; with --token-file it takes that one, on any address. A request without it is
// 401; the header, the cookie a first visit with ?token= sets, and the query each let it in; the
// log never shows it.
#include <gtest/gtest.h>

#include <httplib.h>

#include <filesystem>
#include <regex>

#include <nlohmann/json.hpp>

#include "../support/cli_run.hpp"
#include "../support/serve_process.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;

httplib::Client client(const testing::ServeProcess& s) {
    httplib::Client c("127.0.0.1", s.port);
    c.set_read_timeout(30, 0);
    return c;
}

void expect_the_token_guards_every_request(const testing::ServeProcess& s, const std::string& token) {
    auto c = client(s);
    for (const char* path : {"/", "/api/products", "/api/algorithms", "/report?product=motor_drive"}) {
        const auto refused = c.Get(path);
        ASSERT_TRUE(refused) << path;
        EXPECT_EQ(refused->status, 401) << path;
        EXPECT_EQ(refused->get_header_value("WWW-Authenticate"), "Bearer");
        EXPECT_NE(refused->body.find("needs its access token"), std::string::npos) << refused->body;
    }
    const auto wrong = c.Get("/api/products", {{"Authorization", "Bearer " + std::string(token.size(), 'x')}});
    EXPECT_EQ(wrong->status, 401);
    const auto header = c.Get("/api/products", {{"Authorization", "Bearer " + token}});
    EXPECT_EQ(header->status, 200) << header->body;
    // A first visit by the printed link sets the cookie the page's own requests then carry.
    const auto visit = c.Get("/?token=" + token);
    EXPECT_EQ(visit->status, 200);
    const std::string cookie = visit->get_header_value("Set-Cookie");
    EXPECT_EQ(cookie, "asmplan_token=" + token + "; Path=/; HttpOnly; SameSite=Strict");
    const auto with_cookie = c.Get("/api/products", {{"Cookie", "theme=dark; asmplan_token=" + token}});
    EXPECT_EQ(with_cookie->status, 200);
    // A write needs it too.
    const auto write = c.Post("/api/solve", R"({"product": "motor_drive"})", "application/json");
    EXPECT_EQ(write->status, 401);
    // The request lines (one per request, from the first) never show the token.
    const std::string log = testing::file_text(s.log);
    const auto requests = log.find("127.0.0.1 \"GET /\" 401");
    ASSERT_NE(requests, std::string::npos) << log;
    EXPECT_EQ(log.find(token, requests), std::string::npos) << "the request log shows the token: " << log;
    EXPECT_NE(log.find("\"GET /?token=(token)\" 200"), std::string::npos) << log;
}

TEST(ServeToken, AServerBeyondLoopbackMakesUpAndPrintsItsToken) {
    testing::ScratchDir dir;
    testing::ServeProcess s;
    ASSERT_TRUE(
        s.start({"--db", testing::binary_dir() + "/asmplan.db", "--host", "0.0.0.0", "--port", "0"}, dir.path("serve.log")))
        << testing::file_text(dir.path("serve.log"));
    std::string token;
    for (int k = 0; k < 100 && token.empty(); ++k) {
        std::smatch m;
        const std::string log = testing::file_text(s.log);
        const std::regex printed("access token ([0-9a-f]{32}): open http://0\\.0\\.0\\.0:[0-9]+/\\?token=\\1 once");
        if (std::regex_search(log, m, printed)) token = m[1];
        else std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ASSERT_EQ(token.size(), 32u) << testing::file_text(s.log);
    expect_the_token_guards_every_request(s, token);
}

TEST(ServeToken, ATokenFileIsUsedOnAnyAddressAndABadOneIsRefused) {
    testing::ScratchDir dir;
    const std::string token = "correct-horse-battery-staple";
    const std::string file = dir.write("token", token + "\n");
    testing::ServeProcess s;
    ASSERT_TRUE(
        s.start({"--db", testing::binary_dir() + "/asmplan.db", "--port", "0", "--token-file", file}, dir.path("serve.log")))
        << testing::file_text(dir.path("serve.log"));
    EXPECT_NE(testing::file_text(s.log).find("access token: the one in " + file), std::string::npos);
    expect_the_token_guards_every_request(s, token);
    for (const std::string& bad : {std::string("short"), std::string("has spaces in it, so no"), std::string()}) {
        const std::string bad_file = dir.write("bad", bad + "\n");
        const testing::CliResult r =
            testing::run({"serve", "--db", testing::binary_dir() + "/asmplan.db", "--port", "0", "--token-file", bad_file});
        EXPECT_EQ(r.code, 2) << bad;
        EXPECT_NE(r.err.find(bad_file + ": an access token is one line of 16 to 256 characters"), std::string::npos) << r.err;
    }
}

}  // namespace
}  // namespace asmplan
