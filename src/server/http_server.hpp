// SPDX-License-Identifier: Apache-2.0
// serve's connections: one thread reads every request and writes every answer, without
// blocking (poll), and a few workers run the complete requests it hands them. A slow client
// therefore holds a connection slot, never a worker: it has a deadline for its whole request
// and for taking its answer, and the limits of server/http_message.hpp bound what it can send.
// The signals that stop the server are taken by the same poll, so a stop is seen at once
// whatever the clients do.
#pragma once

#include <signal.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

#include "server/http_message.hpp"

namespace asmplan {

struct HttpServerOptions {
    std::string host = "127.0.0.1";
    int port = 8080;  // 0: any free port
    HttpLimits limits;
    int workers = 4;
    std::size_t max_connections = 256;  // beyond: 503 at once, and closed
    std::size_t max_queued = 64;        // complete requests waiting for a worker; beyond: 503
    std::size_t max_requests_per_connection = 100;
    std::chrono::milliseconds request_deadline{10000};  // from a request's first byte to its last
    std::chrono::milliseconds idle_timeout{5000};       // a kept connection with no request
    std::chrono::milliseconds write_deadline{30000};    // for the client to take an answer
    HttpHeaders default_headers;                        // sent with every answer, a refusal too
};

// May write the requests route captures (HttpRequest::matches).
using HttpHandler = std::function<void(HttpRequest&, HttpResponse&)>;
// The answer to a request refused before it was whole: its status and why.
using HttpRefusal = std::function<HttpResponse(int status, const std::string& message)>;
// Called once per answer, from a worker or the connection thread.
using HttpLogger = std::function<void(const HttpRequest&, const HttpResponse&)>;

class HttpServer {
public:
    // Binds the address (SO_REUSEADDR, not SO_REUSEPORT: a second server on a port in use fails
    // rather than sharing it). Throws InputError when it cannot.
    explicit HttpServer(HttpServerOptions options);
    ~HttpServer();
    HttpServer(const HttpServer&) = delete;
    HttpServer& operator=(const HttpServer&) = delete;

    int port() const { return port_; }

    // Serves until one of `stop_signals` arrives; the caller has blocked them in every thread.
    // Returns once the connections are closed and the workers joined.
    void run(const HttpHandler& handler, const HttpRefusal& refusal, const HttpLogger& logger, const sigset_t& stop_signals);

private:
    HttpServerOptions options_;
    int listener_ = -1;
    int port_ = 0;
};

}  // namespace asmplan
