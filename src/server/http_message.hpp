// SPDX-License-Identifier: Apache-2.0
// HTTP/1.1 messages as serve reads and writes them (RFC 9112), held to limits before a byte
// more is read: the request line, the header block's size and count, and a body that must come
// with a Content-Length (no chunked transfer coding) of at most 64 KiB. The reader is fed bytes
// as they arrive and decides as soon as the bytes it holds allow; it never reads past a limit,
// so a client that sends without end costs the server at most the limits' bytes.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace asmplan {

struct HttpLimits {
    std::size_t request_line = 8 * 1024;   // beyond: 414
    std::size_t header_bytes = 16 * 1024;  // the header lines together; beyond: 431
    std::size_t header_count = 64;         // beyond: 431
    std::size_t body_bytes = 64 * 1024;    // beyond: 413
    std::size_t query_parameters = 64;     // beyond: 414
};

using HttpHeaders = std::vector<std::pair<std::string, std::string>>;

struct HttpRequest {
    std::string method;                              // as sent: a token of at most 16 characters
    std::string target;                              // as sent, e.g. "/report?product=a%20b&plan=3"
    std::string path;                                // the target's path, percent-decoded
    std::string version;                             // "HTTP/1.1" or "HTTP/1.0"
    HttpHeaders headers;                             // in order, names as sent
    std::multimap<std::string, std::string> params;  // the query, decoded ('+' is a space)
    std::string body;
    std::string remote_addr;           // set by the server
    std::vector<std::string> matches;  // the route's captures, set by the router

    // Header names compare without case; the first of several is the one returned.
    bool has_header(std::string_view name) const;
    std::string header(std::string_view name) const;
    bool has_param(const std::string& name) const { return params.count(name) > 0; }
    std::string param(const std::string& name) const;
    // Whether the client asked to keep the connection: HTTP/1.1 unless "Connection: close".
    bool keep_alive() const;
};

struct HttpResponse {
    int status = 200;
    HttpHeaders headers;
    std::string body;

    void set_header(const std::string& name, const std::string& value);
    void set_content(std::string content, const std::string& content_type);
};

// Reads one request after another from a connection's bytes.
class RequestReader {
public:
    enum class State { Incomplete, Complete, Refused };

    explicit RequestReader(HttpLimits limits = {}) : limits_(limits) {}

    // Takes the bytes that arrived and says where the current request stands. After Refused,
    // refusal_status() and refusal_message() say why; the connection is to be answered and closed.
    State feed(std::string_view bytes);
    // The complete request; the reader then goes on with the bytes that followed it.
    HttpRequest take();

    bool started() const { return !buffer_.empty(); }  // some of the next request has arrived
    int refusal_status() const { return refusal_status_; }
    const std::string& refusal_message() const { return refusal_message_; }

private:
    State refuse(int status, std::string message);
    State parse_head(std::string_view head);

    HttpLimits limits_;
    std::string buffer_;
    std::size_t scanned_ = 0;    // how far the search for the head's end has looked
    std::size_t head_size_ = 0;  // set once the head is parsed
    std::size_t body_size_ = 0;
    HttpRequest request_;
    State state_ = State::Incomplete;
    int refusal_status_ = 0;
    std::string refusal_message_;
};

// The response's bytes: status line, headers with Content-Length and Connection, then the body
// unless `with_body` is false (an answer to HEAD).
std::string serialize_response(const HttpResponse& response, bool with_body, bool keep_alive);
std::string_view reason_phrase(int status);

}  // namespace asmplan
