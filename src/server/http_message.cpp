// SPDX-License-Identifier: Apache-2.0
// RFC 9112 (HTTP/1.1 message syntax), sections 2-6, for a server: request-line, field lines,
// Content-Length framing. Departs from it where a small local server need not follow: the
// chunked transfer coding is refused (411) rather than decoded, obsolete line folding is refused
// (400, as 5.2 allows), a bare LF ends a line (2.2 allows it), and only origin-form targets
// ("/path?query") are read, as no proxy is asked.
#include "server/http_message.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace asmplan {

namespace {

bool same_name(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

// RFC 9110 5.6.2: the characters of a token (a method, a field name).
bool token_character(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("!#$%&'*+-.^_`|~").find(c) != std::string_view::npos;
}

bool token(std::string_view text) { return !text.empty() && std::all_of(text.begin(), text.end(), token_character); }

// RFC 9110 5.5: a field value is visible characters, spaces and tabs (and obs-text).
bool field_value(std::string_view text) {
    return std::all_of(text.begin(), text.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u == '\t' || u >= 0x20 ? u != 0x7F : false;
    });
}

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// Percent-decoding (RFC 3986 2.1); false for a bad escape or one that makes a NUL.
bool percent_decode(std::string_view text, bool plus_is_space, std::string& out) {
    out.clear();
    for (std::size_t k = 0; k < text.size(); ++k) {
        if (text[k] == '%') {
            if (k + 2 >= text.size()) return false;
            const int high = hex_digit(text[k + 1]);
            const int low = hex_digit(text[k + 2]);
            if (high < 0 || low < 0 || (high == 0 && low == 0)) return false;
            out += static_cast<char>(high * 16 + low);
            k += 2;
        } else if (plus_is_space && text[k] == '+') {
            out += ' ';
        } else {
            out += text[k];
        }
    }
    return true;
}

std::string_view trimmed(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
    return text;
}

}  // namespace

bool HttpRequest::has_header(std::string_view name) const {
    return std::any_of(headers.begin(), headers.end(), [&](const auto& h) { return same_name(h.first, name); });
}

std::string HttpRequest::header(std::string_view name) const {
    for (const auto& [key, value] : headers)
        if (same_name(key, name)) return value;
    return {};
}

std::string HttpRequest::param(const std::string& name) const {
    const auto it = params.find(name);
    return it == params.end() ? std::string() : it->second;
}

bool HttpRequest::keep_alive() const {
    if (version != "HTTP/1.1") return false;
    const std::string connection = header("Connection");
    return !same_name(trimmed(connection), "close");
}

void HttpResponse::set_header(const std::string& name, const std::string& value) {
    for (auto& [key, existing] : headers)
        if (same_name(key, name)) {
            existing = value;
            return;
        }
    headers.emplace_back(name, value);
}

void HttpResponse::set_content(std::string content, const std::string& content_type) {
    body = std::move(content);
    set_header("Content-Type", content_type);
}

RequestReader::State RequestReader::refuse(int status, std::string message) {
    refusal_status_ = status;
    refusal_message_ = std::move(message);
    state_ = State::Refused;
    return state_;
}

RequestReader::State RequestReader::feed(std::string_view bytes) {
    if (state_ == State::Refused) return state_;
    // Bytes beyond the current request's are kept for the next one, up to a second request's
    // limits; the server reads no more while a request is being answered, so no more arrive.
    const std::size_t most = 2 * (limits_.request_line + limits_.header_bytes + limits_.body_bytes + 4);
    buffer_.append(bytes.substr(0, most - std::min(most, buffer_.size())));
    if (state_ == State::Complete) return state_;
    if (head_size_ == 0) {
        // RFC 9112 2.2: empty lines before a request-line are ignored.
        const std::size_t first = buffer_.find_first_not_of("\r\n");
        if ((first == std::string::npos ? buffer_.size() : first) > 64) return refuse(400, "malformed request");
        if (first == std::string::npos) return state_;
        if (first > 0) {
            buffer_.erase(0, first);
            scanned_ = 0;
        }
        // The head ends at the first empty line; the search goes on where it stopped.
        std::size_t end = std::string::npos;
        std::size_t end_size = 0;
        for (std::size_t at = buffer_.find('\n', scanned_); at != std::string::npos; at = buffer_.find('\n', at + 1)) {
            if (at + 1 < buffer_.size() && buffer_[at + 1] == '\n') {
                end = at;
                end_size = 2;
                break;
            }
            if (at + 2 < buffer_.size() && buffer_[at + 1] == '\r' && buffer_[at + 2] == '\n') {
                end = at;
                end_size = 3;
                break;
            }
            if (at + 2 >= buffer_.size()) break;
            scanned_ = at + 1;
        }
        if (end == std::string::npos) {
            const std::size_t line_end = buffer_.find('\n');
            if ((line_end == std::string::npos ? buffer_.size() : line_end) > limits_.request_line)
                return refuse(414, "the request line is longer than this server reads");
            if (buffer_.size() > limits_.request_line + limits_.header_bytes)
                return refuse(431, "the request's headers are larger than this server reads");
            return state_;
        }
        if (parse_head(std::string_view(buffer_).substr(0, end + 1)) == State::Refused) return state_;
        head_size_ = end + end_size;
    }
    if (buffer_.size() >= head_size_ + body_size_) {
        request_.body = buffer_.substr(head_size_, body_size_);
        state_ = State::Complete;
    }
    return state_;
}

RequestReader::State RequestReader::parse_head(std::string_view head) {
    request_ = HttpRequest{};
    std::vector<std::string_view> lines;
    for (std::size_t at = 0; at < head.size();) {
        const std::size_t end = head.find('\n', at);
        std::string_view line = head.substr(at, end - at);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.find('\r') != std::string_view::npos) return refuse(400, "malformed request: a bare carriage return");
        lines.push_back(line);
        at = end + 1;
    }
    // The request-line: method SP request-target SP HTTP-version.
    const std::string_view line = lines.front();
    if (line.size() > limits_.request_line) return refuse(414, "the request line is longer than this server reads");
    const std::size_t first_space = line.find(' ');
    const std::size_t last_space = line.rfind(' ');
    if (first_space == std::string_view::npos || last_space == first_space)
        return refuse(400, "malformed request: the request line is not METHOD TARGET HTTP/1.1");
    const std::string_view method = line.substr(0, first_space);
    const std::string_view target = line.substr(first_space + 1, last_space - first_space - 1);
    const std::string_view version = line.substr(last_space + 1);
    if (!token(method) || method.size() > 16) return refuse(400, "malformed request: the method is not a token");
    if (version != "HTTP/1.1" && version != "HTTP/1.0") {
        if (version.size() == 8 && version.substr(0, 5) == "HTTP/" && std::isdigit(static_cast<unsigned char>(version[5])) &&
            version[6] == '.' && std::isdigit(static_cast<unsigned char>(version[7])))
            return refuse(505, "this server speaks HTTP/1.1 and HTTP/1.0");
        return refuse(400, "malformed request: the request line is not METHOD TARGET HTTP/1.1");
    }
    if (target.empty() || target.front() != '/' ||
        !std::all_of(target.begin(), target.end(), [](char c) { return c > 0x20 && c < 0x7F; }))
        return refuse(400, "malformed request: the target must be a path beginning with /, in visible ASCII");
    request_.method = std::string(method);
    request_.target = std::string(target);
    request_.version = std::string(version);
    const std::size_t question = target.find('?');
    const std::string_view path = target.substr(0, question);
    if (!percent_decode(path.substr(0, path.find('#')), false, request_.path))
        return refuse(400, "malformed request: a bad percent escape in the path");
    if (question != std::string_view::npos) {
        std::string_view query = target.substr(question + 1);
        query = query.substr(0, query.find('#'));
        std::size_t count = 0;
        for (std::size_t at = 0; at <= query.size();) {
            const std::size_t end = std::min(query.find('&', at), query.size());
            const std::string_view pair = query.substr(at, end - at);
            at = end + 1;
            if (pair.empty()) continue;
            if (++count > limits_.query_parameters)
                return refuse(414, "the request has more query parameters than this server reads");
            const std::size_t equals = pair.find('=');
            std::string name;
            std::string value;
            if (!percent_decode(pair.substr(0, equals), true, name) ||
                (equals != std::string_view::npos && !percent_decode(pair.substr(equals + 1), true, value)))
                return refuse(400, "malformed request: a bad percent escape in the query");
            request_.params.emplace(std::move(name), std::move(value));
        }
    }
    // The field lines.
    std::size_t header_bytes = 0;
    for (std::size_t k = 1; k < lines.size(); ++k) {
        const std::string_view field = lines[k];
        header_bytes += field.size() + 2;
        if (header_bytes > limits_.header_bytes) return refuse(431, "the request's headers are larger than this server reads");
        if (k > limits_.header_count)
            return refuse(431, fmt::format("the request has more than {} headers", limits_.header_count));
        if (field.empty() || field.front() == ' ' || field.front() == '\t')
            return refuse(400, "malformed request: a folded header line");
        const std::size_t colon = field.find(':');
        if (colon == std::string_view::npos || !token(field.substr(0, colon)))
            return refuse(400, "malformed request: a header line is not NAME: VALUE");
        const std::string_view value = trimmed(field.substr(colon + 1));
        if (!field_value(value)) return refuse(400, "malformed request: a control character in a header value");
        request_.headers.emplace_back(std::string(field.substr(0, colon)), std::string(value));
    }
    const auto count = [&](std::string_view name) {
        return std::count_if(request_.headers.begin(), request_.headers.end(),
                             [&](const auto& h) { return same_name(h.first, name); });
    };
    if (count("Host") > 1 || (request_.version == "HTTP/1.1" && count("Host") == 0))
        return refuse(400, "malformed request: an HTTP/1.1 request carries exactly one Host header");
    // Only a body with a length is read, and only up to the limit: a chunked one, or one without a
    // length, is refused before a byte of it is read.
    const bool takes_body = request_.method == "POST" || request_.method == "PUT" || request_.method == "PATCH";
    if (count("Transfer-Encoding") > 0 || (takes_body && count("Content-Length") == 0))
        return refuse(411, "a request body must come with a Content-Length (no Transfer-Encoding), of at most 64 KiB");
    if (count("Content-Length") > 1) return refuse(400, "malformed request: more than one Content-Length");
    if (count("Content-Length") == 1) {
        const std::string length = request_.header("Content-Length");
        if (length.empty() || length.size() > 18 ||
            !std::all_of(length.begin(), length.end(), [](char c) { return c >= '0' && c <= '9'; }))
            return refuse(400, "malformed request: the Content-Length is not a number");
        body_size_ = std::stoull(length);
        if (body_size_ > limits_.body_bytes) return refuse(413, "the request body is larger than 64 KiB");
    }
    return state_;
}

HttpRequest RequestReader::take() {
    HttpRequest out = std::move(request_);
    buffer_.erase(0, head_size_ + body_size_);
    request_ = HttpRequest{};
    scanned_ = head_size_ = body_size_ = 0;
    state_ = State::Incomplete;
    return out;
}

std::string_view reason_phrase(int status) {
    switch (status) {
        case 200: return "OK";
        case 202: return "Accepted";
        case 204: return "No Content";
        case 400: return "Bad Request";
        case 401: return "Unauthorized";
        case 403: return "Forbidden";
        case 404: return "Not Found";
        case 405: return "Method Not Allowed";
        case 408: return "Request Timeout";
        case 411: return "Length Required";
        case 413: return "Content Too Large";
        case 414: return "URI Too Long";
        case 415: return "Unsupported Media Type";
        case 421: return "Misdirected Request";
        case 422: return "Unprocessable Content";
        case 431: return "Request Header Fields Too Large";
        case 500: return "Internal Server Error";
        case 503: return "Service Unavailable";
        case 505: return "HTTP Version Not Supported";
        default: return "Status";
    }
}

std::string serialize_response(const HttpResponse& response, bool with_body, bool keep_alive) {
    std::string out = fmt::format("HTTP/1.1 {} {}\r\n", response.status, reason_phrase(response.status));
    for (const auto& [name, value] : response.headers) {
        if (same_name(name, "Content-Length") || same_name(name, "Connection")) continue;
        // A value with a line break would start a header (or a body) of its own: it is cut there.
        out += name;
        out += ": ";
        out += value.substr(0, value.find_first_of("\r\n"));
        out += "\r\n";
    }
    out += fmt::format("Content-Length: {}\r\nConnection: {}\r\n\r\n", response.body.size(), keep_alive ? "keep-alive" : "close");
    if (with_body) out += response.body;
    return out;
}

}  // namespace asmplan
