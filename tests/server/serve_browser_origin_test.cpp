// SPDX-License-Identifier: Apache-2.0
// Issue 31's browser test: a page on another origin (a second local port, as a site the user
// visits would be) tries in Chromium to start a solve and to read the products of a running
// `serve`, in every way a page can without the user: a simple text/plain POST, a JSON POST, a
// form posted into a hidden frame, a read of /api/products. None writes a plan or reads a
// product. A DNS-rebinding name (resolved to 127.0.0.1 by the browser) is refused.
#include <gtest/gtest.h>

#include <httplib.h>

#include <filesystem>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "../support/cli_run.hpp"
#include "../support/devtools.hpp"
#include "../support/paths.hpp"
#include "../support/serve_process.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The other site's page: each attempt's outcome in window.results, then results.done.
const char* hostile_page = R"HTML(<!doctype html><html><body>
<iframe name="sink" style="display:none"></iframe>
<script>
const target = 'http://127.0.0.1:PORT';
const body = JSON.stringify({product: 'motor_drive', algorithm: 'exact'});
window.results = {};
async function attempt(name, f) {
  try { results[name] = await f(); } catch (e) { results[name] = 'blocked: ' + e.name; }
}
(async () => {
  await attempt('text_plain_post', async () => {
    const r = await fetch(target + '/api/solve', {method: 'POST', mode: 'no-cors', body, headers: {'Content-Type': 'text/plain'}});
    return 'sent, answer ' + r.type;
  });
  await attempt('json_post', async () => {
    const r = await fetch(target + '/api/solve', {method: 'POST', body, headers: {'Content-Type': 'application/json'}});
    return 'status ' + r.status;
  });
  await attempt('read_products', async () => {
    const r = await fetch(target + '/api/products');
    return 'read ' + (await r.text()).slice(0, 40);
  });
  await attempt('form_post', async () => {
    const form = document.createElement('form');
    form.method = 'post';
    form.enctype = 'text/plain';
    form.target = 'sink';
    form.action = target + '/api/solve';
    const field = document.createElement('input');
    field.name = '{"product": "motor_drive", "x": "';
    field.value = '"}';
    form.appendChild(field);
    document.body.appendChild(form);
    form.submit();
    await new Promise(done => setTimeout(done, 1500));
    return 'submitted';
  });
  results.done = true;
})();
</script></body></html>)HTML";

TEST(ServeBrowser, APageOnAnotherOriginCannotWriteAPlanOrReadAProduct) {
    ASSERT_EQ(std::system("command -v chromium > /dev/null 2>&1"), 0) << "chromium is not installed";
    testing::ScratchDir dir("asmplan_serve_origin");

    const std::string db = dir.path("plant.db");
    fs::copy_file(testing::binary_dir() + "/asmplan.db", db);
    testing::ServeProcess serve;
    ASSERT_TRUE(serve.start({"--db", db, "--port", "0"}, dir.path("serve.log"))) << testing::file_text(dir.path("serve.log"));
    httplib::Client ours("127.0.0.1", serve.port);
    auto plans = [&] {
        auto r = ours.Get("/api/plans?product=motor_drive");
        return r && r->status == 200 ? json::parse(r->body).size() : std::size_t{9999};
    };
    const std::size_t plans_before = plans();

    // The other site, on a port of its own.
    httplib::Server site;
    std::string page = hostile_page;
    page.replace(page.find("PORT"), 4, std::to_string(serve.port));
    site.Get("/", [&](const httplib::Request&, httplib::Response& res) { res.set_content(page, "text/html"); });
    const int site_port = site.bind_to_any_port("127.0.0.1");
    ASSERT_GT(site_port, 0);
    std::thread site_thread([&] { site.listen_after_bind(); });

    {
        testing::DevToolsBrowser browser(dir.path("profile"), dir.path("browser.log"),
                                         {"--host-resolver-rules=MAP rebound.example 127.0.0.1"});
        const std::string session = browser.open_page(800, 600);
        ASSERT_TRUE(browser.navigate_until(session, fmt::format("http://127.0.0.1:{}/", site_port),
                                           "window.results && results.done === true"))
            << testing::file_text(dir.path("browser.log"));
        const json results = browser.evaluate(session, "JSON.stringify(results)");
        const json got = json::parse(results.get<std::string>());
        // A simple request is sent (the browser cannot know), but its answer stays opaque and
        // the server refused it; the others never get past the browser or the server.
        EXPECT_EQ(got["text_plain_post"], "sent, answer opaque") << got.dump();
        EXPECT_EQ(got["json_post"], "blocked: TypeError") << got.dump();  // no CORS preflight is granted
        EXPECT_EQ(got["read_products"], "blocked: TypeError") << got.dump();
        EXPECT_EQ(got["form_post"], "submitted") << got.dump();

        // The rebinding name reaches this server's socket, and is refused.
        const std::string rebound = browser.open_page(800, 600);
        ASSERT_TRUE(browser.navigate_until(rebound, fmt::format("http://rebound.example:{}/api/products", serve.port),
                                           "document.body && document.body.textContent.length > 0"));
        const std::string text = browser.evaluate(rebound, "document.body.textContent").get<std::string>();
        EXPECT_NE(text.find("answers only to the address it listens on"), std::string::npos) << text;
        EXPECT_EQ(text.find("motor_drive"), std::string::npos) << "a product was read: " << text;
    }
    site.stop();
    site_thread.join();

    // What the server saw: each request refused for its Origin (the text/plain fetch, the JSON
    // one's preflight, the read, the form), no solve started, no plan written.
    const std::string log = testing::file_text(dir.path("serve.log"));
    EXPECT_EQ(log.find("\"POST /api/solve\" 202"), std::string::npos) << log;
    EXPECT_NE(log.find("\"POST /api/solve\" 403"), std::string::npos) << log;
    EXPECT_NE(log.find("\"OPTIONS /api/solve\" 403"), std::string::npos) << log;
    EXPECT_NE(log.find("\"GET /api/products\" 403"), std::string::npos) << "the read was answered: " << log;
    EXPECT_EQ(log.find("\"GET /api/products\" 200"), std::string::npos) << log;
    EXPECT_NE(log.find("\"GET /api/products\" 421"), std::string::npos) << log;
    EXPECT_EQ(plans(), plans_before);
}

}  // namespace
}  // namespace asmplan
