// SPDX-License-Identifier: Apache-2.0
// serve's connection layer (server/http_server.hpp), in this process with short deadlines:
// slow and silent clients hold no worker, a stop is seen at once whatever the clients do, and
// the limits are answered while the client is still sending.
#include "server/http_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <pthread.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace asmplan {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A server on a free loopback port in a thread of its own, stopped by a SIGUSR1 sent to that
// thread alone (which blocks it; the test's other threads never see it).
class RunningServer {
public:
    explicit RunningServer(HttpServerOptions options) : server_(prepare(std::move(options))) {
        ready_ = false;
        thread_ = std::thread([this] {
            sigset_t stop;
            sigemptyset(&stop);
            sigaddset(&stop, SIGUSR1);
            pthread_sigmask(SIG_BLOCK, &stop, nullptr);
            ready_ = true;
            server_.run(
                [](HttpRequest& req, HttpResponse& res) {
                    if (req.path == "/throw") throw std::runtime_error("a secret the client must not see");
                    if (req.path == "/big") {
                        res.set_content(std::string(std::size_t{8} << 20, 'x'), "text/plain");
                        return;
                    }
                    res.set_content(req.method + " " + req.path + " " + req.body, "text/plain");
                },
                [](int status, const std::string& message) {
                    HttpResponse res;
                    res.status = status;
                    res.set_content(message, "text/plain");
                    return res;
                },
                [this](const HttpRequest&, const HttpResponse&) { ++answered; }, stop);
        });
        while (!ready_) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ~RunningServer() { stop(); }

    // Returns how long the server took to return from run().
    double stop() {
        if (!thread_.joinable()) return 0;
        const auto start = Clock::now();
        pthread_kill(thread_.native_handle(), SIGUSR1);
        thread_.join();
        return seconds_since(start);
    }
    int port() const { return server_.port(); }
    std::atomic<int> answered{0};

private:
    static HttpServerOptions prepare(HttpServerOptions options) {
        options.host = "127.0.0.1";
        options.port = 0;
        options.default_headers = {{"X-Frame-Options", "SAMEORIGIN"}};
        return options;
    }
    HttpServer server_;
    std::atomic<bool> ready_{false};
    std::thread thread_;
};

int connect_to(int port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (fd < 0 || ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) ADD_FAILURE() << "no connection";
    return fd;
}

void send_all(int fd, const std::string& bytes) {
    ASSERT_EQ(::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL), static_cast<ssize_t>(bytes.size()));
}

// What arrives until the server closes the connection, or `seconds` pass.
std::string read_until_closed(int fd, double seconds = 10) {
    std::string got;
    char buffer[4096];
    const auto start = Clock::now();
    pollfd p{fd, POLLIN, 0};
    for (ssize_t n = 1; n > 0 && seconds_since(start) < seconds;) {
        if (::poll(&p, 1, 100) != 1) continue;
        n = ::recv(fd, buffer, sizeof buffer, 0);
        if (n > 0) got.append(buffer, static_cast<std::size_t>(n));
    }
    return got;
}

// One request on a new connection, answered and closed; how long it took in `took`.
std::string ask(int port, const std::string& request, double& took) {
    const auto start = Clock::now();
    const int fd = connect_to(port);
    send_all(fd, request);
    std::string answer = read_until_closed(fd);
    took = seconds_since(start);
    ::close(fd);
    return answer;
}

const std::string kGet = "GET /ping HTTP/1.1\r\nHost: h\r\nConnection: close\r\n\r\n";

TEST(HttpServer, SlowAndSilentClientsHoldNoWorker) {
    HttpServerOptions options;
    options.workers = 2;
    options.request_deadline = std::chrono::milliseconds(1500);
    options.idle_timeout = std::chrono::milliseconds(1000);
    RunningServer server(options);
    // 8 clients that sent part of a head and wait, 8 that sent nothing, and one that sends a
    // byte every 50 ms, each holding a connection, all more than the workers.
    std::vector<int> partial;
    std::vector<int> silent;
    for (int k = 0; k < 8; ++k) {
        partial.push_back(connect_to(server.port()));
        send_all(partial.back(), "GET /slow HTTP/1.1\r\nHost: h\r\nX-Waiting: ");
        silent.push_back(connect_to(server.port()));
    }
    const int dribbler = connect_to(server.port());
    std::atomic<bool> dribbling{true};
    std::thread drip([&] {
        const std::string head = "GET /drip HTTP/1.1\r\nHost: h\r\nX: " + std::string(200, 'd');
        for (std::size_t k = 0; dribbling && k < head.size(); ++k) {
            if (::send(dribbler, head.data() + k, 1, MSG_NOSIGNAL) != 1) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
    });
    // Meanwhile every other request is answered at once (the bound: within 1 s).
    double slowest = 0;
    for (int k = 0; k < 20; ++k) {
        double took = 0;
        const std::string answer = ask(server.port(), kGet, took);
        EXPECT_EQ(answer.rfind("HTTP/1.1 200 OK\r\n", 0), 0u) << answer;
        EXPECT_NE(answer.find("\r\nX-Frame-Options: SAMEORIGIN\r\n"), std::string::npos) << answer;
        EXPECT_NE(answer.find("GET /ping"), std::string::npos) << answer;
        slowest = std::max(slowest, took);
    }
    EXPECT_LT(slowest, 1.0) << "a request waited behind the slow clients";
    // A partial request is answered 408 at its deadline; a silent connection is closed.
    for (int fd : partial) {
        const std::string answer = read_until_closed(fd, 5);
        EXPECT_EQ(answer.rfind("HTTP/1.1 408 Request Timeout\r\n", 0), 0u) << answer;
        EXPECT_NE(answer.find("did not arrive whole within 1 s"), std::string::npos) << answer;
        ::close(fd);
    }
    for (int fd : silent) {
        EXPECT_EQ(read_until_closed(fd, 5), "");
        ::close(fd);
    }
    // The deadline runs from a request's first byte: sending slowly does not extend it.
    const auto start = Clock::now();
    const std::string dripped = read_until_closed(dribbler, 5);
    EXPECT_EQ(dripped.rfind("HTTP/1.1 408", 0), 0u) << dripped;
    EXPECT_LT(seconds_since(start), 4.0);
    dribbling = false;
    drip.join();
    ::close(dribbler);
}

TEST(HttpServer, LimitsAreAnsweredWhileTheClientIsStillSending) {
    RunningServer server(HttpServerOptions{});
    // A body larger than the limit: 413 on the head alone, the body never sent.
    int fd = connect_to(server.port());
    send_all(fd, "POST /a HTTP/1.1\r\nHost: h\r\nContent-Type: application/json\r\nContent-Length: 100000\r\n\r\n");
    std::string answer = read_until_closed(fd, 5);
    EXPECT_EQ(answer.rfind("HTTP/1.1 413", 0), 0u) << answer;
    ::close(fd);
    // Headers without end: 431 once the limit is passed, whatever the client sends after.
    fd = connect_to(server.port());
    send_all(fd, "GET / HTTP/1.1\r\nHost: h\r\n");
    std::string flood;
    for (int k = 0; k < 2000; ++k) flood += "X-Flood-" + std::to_string(k) + ": 1\r\n";
    ::send(fd, flood.data(), flood.size(), MSG_NOSIGNAL);  // the server may close before all is sent
    answer = read_until_closed(fd, 5);
    EXPECT_EQ(answer.rfind("HTTP/1.1 431", 0), 0u) << answer.substr(0, 200);
    ::close(fd);
}

TEST(HttpServer, AKeptConnectionAnswersPipelinedRequestsInOrder) {
    RunningServer server(HttpServerOptions{});
    const int fd = connect_to(server.port());
    send_all(fd,
             "GET /one HTTP/1.1\r\nHost: h\r\n\r\n"
             "POST /two HTTP/1.1\r\nHost: h\r\nContent-Length: 3\r\n\r\nabc"
             "HEAD /three HTTP/1.1\r\nHost: h\r\nConnection: close\r\n\r\n");
    const std::string answers = read_until_closed(fd, 5);
    ::close(fd);
    const std::size_t one = answers.find("GET /one");
    const std::size_t two = answers.find("POST /two abc");
    const std::size_t three = answers.find("Content-Length: 12\r\nConnection: close\r\n\r\n");  // "HEAD /three "
    ASSERT_NE(one, std::string::npos) << answers;
    ASSERT_NE(two, std::string::npos) << answers;
    ASSERT_NE(three, std::string::npos) << answers;
    EXPECT_LT(one, two);
    EXPECT_LT(two, three);
    EXPECT_EQ(answers.substr(answers.size() - 4), "\r\n\r\n") << "HEAD is answered without a body";
}

TEST(HttpServer, ConnectionsBeyondTheLimitAndAFailingHandlerGetAnAnswer) {
    HttpServerOptions options;
    options.max_connections = 4;
    RunningServer server(options);
    std::vector<int> held;
    for (int k = 0; k < 4; ++k) held.push_back(connect_to(server.port()));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // accepted before the next
    double took = 0;
    const std::string refused = ask(server.port(), kGet, took);
    EXPECT_EQ(refused.rfind("HTTP/1.1 503", 0), 0u) << refused;
    for (int fd : held) ::close(fd);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::string failed = ask(server.port(), "GET /throw HTTP/1.1\r\nHost: h\r\nConnection: close\r\n\r\n", took);
    EXPECT_EQ(failed.rfind("HTTP/1.1 500", 0), 0u) << failed;
    EXPECT_EQ(failed.find("secret"), std::string::npos) << failed;
}

TEST(HttpServer, AStopIsSeenAtOnceWhateverTheClientsDo) {
    RunningServer server(HttpServerOptions{});
    std::vector<int> clients;
    for (int k = 0; k < 8; ++k) {
        clients.push_back(connect_to(server.port()));
        send_all(clients.back(), "GET /slow HTTP/1.1\r\nHost: h\r\n");
    }
    // And one that asks for 8 MiB and reads none of it.
    clients.push_back(connect_to(server.port()));
    send_all(clients.back(), "GET /big HTTP/1.1\r\nHost: h\r\n\r\n");
    while (server.answered < 1) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_LT(server.stop(), 1.0);
    for (int fd : clients) ::close(fd);
}

}  // namespace
}  // namespace asmplan
