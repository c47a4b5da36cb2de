// SPDX-License-Identifier: Apache-2.0
// serve's request reader (server/http_message.hpp): the message syntax of RFC 9112 and the
// limits that bound what a client can make the server hold.
#include "server/http_message.hpp"

#include <gtest/gtest.h>

#include <string>

namespace asmplan {
namespace {

using State = RequestReader::State;

const std::string kPost =
    "POST /api/solve HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nContent-Type: application/json\r\nContent-Length: 22\r\n\r\n"
    "{\"product\": \"pump  1\"}";

// The status a reader refuses `bytes` with, 0 when it reads a whole request, -1 when it waits.
int refusal(const std::string& bytes, HttpLimits limits = {}) {
    RequestReader reader(limits);
    const State state = reader.feed(bytes);
    return state == State::Refused ? reader.refusal_status() : state == State::Complete ? 0 : -1;
}

TEST(HttpMessage, ARequestIsReadTheSameByteByByteAsWhole) {
    RequestReader whole;
    ASSERT_EQ(whole.feed(kPost), State::Complete);
    const HttpRequest expected = whole.take();
    EXPECT_EQ(expected.method, "POST");
    EXPECT_EQ(expected.path, "/api/solve");
    EXPECT_EQ(expected.header("content-type"), "application/json");
    EXPECT_EQ(expected.body, R"({"product": "pump  1"})");
    EXPECT_TRUE(expected.keep_alive());

    RequestReader bytewise;
    for (std::size_t k = 0; k + 1 < kPost.size(); ++k) ASSERT_EQ(bytewise.feed(kPost.substr(k, 1)), State::Incomplete) << k;
    ASSERT_EQ(bytewise.feed(kPost.substr(kPost.size() - 1)), State::Complete);
    const HttpRequest got = bytewise.take();
    EXPECT_EQ(got.headers, expected.headers);
    EXPECT_EQ(got.body, expected.body);
}

TEST(HttpMessage, PipelinedRequestsAreReadOneAfterAnother) {
    RequestReader reader;
    const std::string get = "GET /report?product=gear%20pump&plan=3&x=a+b HTTP/1.1\nHost: h\n\n";
    ASSERT_EQ(reader.feed(get + kPost), State::Complete);
    const HttpRequest first = reader.take();
    EXPECT_EQ(first.path, "/report");
    EXPECT_EQ(first.param("product"), "gear pump");  // a bare LF ends a line (RFC 9112 2.2)
    EXPECT_EQ(first.param("x"), "a b");
    EXPECT_EQ(first.param("plan"), "3");
    EXPECT_TRUE(first.body.empty());
    ASSERT_EQ(reader.feed({}), State::Complete);
    EXPECT_EQ(reader.take().method, "POST");
    EXPECT_FALSE(reader.started());
}

TEST(HttpMessage, ABodyMustComeWithALengthWithinTheLimit) {
    // Refused on the head alone: the body is never waited for.
    EXPECT_EQ(refusal("POST /api/solve HTTP/1.1\r\nHost: h\r\nTransfer-Encoding: chunked\r\n\r\n"), 411);
    EXPECT_EQ(refusal("POST /api/solve HTTP/1.1\r\nHost: h\r\n\r\n"), 411);
    EXPECT_EQ(refusal("GET / HTTP/1.1\r\nHost: h\r\nTransfer-Encoding: gzip, chunked\r\n\r\n"), 411);
    EXPECT_EQ(refusal("POST /api/solve HTTP/1.1\r\nHost: h\r\nContent-Length: 65537\r\n\r\n"), 413);
    EXPECT_EQ(refusal("POST /api/solve HTTP/1.1\r\nHost: h\r\nContent-Length: 65536\r\n\r\n"), -1);
    EXPECT_EQ(refusal("POST / HTTP/1.1\r\nHost: h\r\nContent-Length: 2\r\nContent-Length: 2\r\n\r\nab"), 400);
    EXPECT_EQ(refusal("POST / HTTP/1.1\r\nHost: h\r\nContent-Length: -1\r\n\r\n"), 400);
    EXPECT_EQ(refusal("POST / HTTP/1.1\r\nHost: h\r\nContent-Length: 99999999999999999999\r\n\r\n"), 400);
}

TEST(HttpMessage, TheHeadIsHeldToItsLimits) {
    const std::string request_line = "GET /" + std::string(8 * 1024, 'a') + " HTTP/1.1\r\n";
    // Refused before the line ends: a client that sends a target without end is cut off.
    EXPECT_EQ(refusal(request_line.substr(0, 8 * 1024 + 10)), 414);
    std::string many = "GET / HTTP/1.1\r\nHost: h\r\n";
    for (int k = 0; k < 64; ++k) many += "X-" + std::to_string(k) + ": v\r\n";
    EXPECT_EQ(refusal(many + "\r\n"), 431);  // 65 headers
    EXPECT_EQ(refusal("GET / HTTP/1.1\r\nHost: h\r\nX: " + std::string(16 * 1024, 'v') + "\r\n\r\n"), 431);
    // Without an end: refused once more than the limits have arrived.
    EXPECT_EQ(refusal("GET / HTTP/1.1\r\nHost: h\r\nX: " + std::string(25 * 1024, 'v')), 431);
    std::string query = "GET /?";
    for (int k = 0; k < 65; ++k) query += "p" + std::to_string(k) + "=1&";
    EXPECT_EQ(refusal(query + " HTTP/1.1\r\nHost: h\r\n\r\n"), 414);
}

TEST(HttpMessage, MalformedRequestsAreRefused) {
    EXPECT_EQ(refusal("GET / HTTP/1.1\r\n\r\n"), 400);  // HTTP/1.1 without Host
    EXPECT_EQ(refusal("GET / HTTP/1.1\r\nHost: a\r\nHost: b\r\n\r\n"), 400);
    EXPECT_EQ(refusal("GET / HTTP/1.0\r\n\r\n"), 0);
    EXPECT_EQ(refusal("GET / HTTP/2.0\r\nHost: h\r\n\r\n"), 505);
    EXPECT_EQ(refusal("GET / HTTX/1.1\r\nHost: h\r\n\r\n"), 400);
    EXPECT_EQ(refusal("GET http://evil.example/ HTTP/1.1\r\nHost: h\r\n\r\n"), 400);
    EXPECT_EQ(refusal("G(T / HTTP/1.1\r\nHost: h\r\n\r\n"), 400);
    EXPECT_EQ(refusal("GET / HTTP/1.1\r\nHost: h\r\n folded\r\n\r\n"), 400);
    EXPECT_EQ(refusal("GET / HTTP/1.1\r\nHost: h\r\nX: a\rb\r\n\r\n"), 400);
    EXPECT_EQ(refusal("GET / HTTP/1.1\r\nHost: h\r\nX: a\x01"
                      "b\r\n\r\n"),
              400);
    EXPECT_EQ(refusal("GET / HTTP/1.1\r\nHost: h\r\nNo colon\r\n\r\n"), 400);
    EXPECT_EQ(refusal("GET /a%00b HTTP/1.1\r\nHost: h\r\n\r\n"), 400);  // a NUL in the path
    EXPECT_EQ(refusal("GET /a%zz HTTP/1.1\r\nHost: h\r\n\r\n"), 400);
    EXPECT_EQ(refusal("GET /?q=%4 HTTP/1.1\r\nHost: h\r\n\r\n"), 400);
    EXPECT_EQ(refusal(std::string(65, '\n')), 400);
    // Up to 64 empty lines before a request are passed over.
    EXPECT_EQ(refusal("\r\n\r\nGET / HTTP/1.1\r\nHost: h\r\n\r\n"), 0);
}

TEST(HttpMessage, AnAnswerHasItsLengthAndNoHeaderCanSplitIt) {
    HttpResponse response;
    response.status = 404;
    response.set_content("{\"error\": \"no\"}", "application/json");
    response.set_header("X-Echo", "a\r\nSet-Cookie: stolen=1");
    response.set_header("Content-Length", "999");  // the real length wins
    const std::string bytes = serialize_response(response, true, false);
    EXPECT_EQ(bytes.rfind("HTTP/1.1 404 Not Found\r\n", 0), 0u) << bytes;
    EXPECT_NE(bytes.find("\r\nX-Echo: a\r\n"), std::string::npos) << bytes;
    EXPECT_EQ(bytes.find("Set-Cookie"), std::string::npos) << bytes;
    EXPECT_NE(bytes.find("\r\nContent-Length: 15\r\nConnection: close\r\n\r\n{\"error\": \"no\"}"), std::string::npos) << bytes;
    EXPECT_EQ(bytes.find("999"), std::string::npos);
    // HEAD: the length of the body a GET would get, and no body.
    const std::string head = serialize_response(response, false, true);
    EXPECT_NE(head.find("Content-Length: 15\r\nConnection: keep-alive\r\n\r\n"), std::string::npos);
    EXPECT_EQ(head.substr(head.size() - 4), "\r\n\r\n");
}

}  // namespace
}  // namespace asmplan
