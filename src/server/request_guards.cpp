// SPDX-License-Identifier: Apache-2.0
#include "server/request_guards.hpp"

#include <fmt/format.h>
#include <ifaddrs.h>
#include <netdb.h>
#include <sys/random.h>

#include <algorithm>
#include <array>

#include "server/server.hpp"
#include "util/errors.hpp"
#include "util/file.hpp"

namespace asmplan {

namespace {

std::string bracketed(const std::string& address) {
    return address.find(':') != std::string::npos && address.front() != '[' ? "[" + address + "]" : address;
}

// The addresses of this machine's interfaces, for a server bound to all of them.
std::vector<std::string> interface_addresses() {
    std::vector<std::string> out;
    ifaddrs* list = nullptr;
    if (getifaddrs(&list) != 0) return out;
    for (ifaddrs* a = list; a; a = a->ifa_next) {
        if (!a->ifa_addr || (a->ifa_addr->sa_family != AF_INET && a->ifa_addr->sa_family != AF_INET6)) continue;
        std::array<char, NI_MAXHOST> host{};
        const socklen_t size = a->ifa_addr->sa_family == AF_INET ? sizeof(sockaddr_in) : sizeof(sockaddr_in6);
        if (getnameinfo(a->ifa_addr, size, host.data(), host.size(), nullptr, 0, NI_NUMERICHOST) == 0) {
            std::string text = host.data();
            if (text.find('%') != std::string::npos) continue;  // a link-local address with its zone: no browser writes it
            out.push_back(bracketed(text));
        }
    }
    freeifaddrs(list);
    return out;
}

// Equal in time that does not depend on where they differ.
bool same_secret(const std::string& a, const std::string& b) {
    if (a.size() != b.size()) return false;
    unsigned char difference = 0;
    for (std::size_t k = 0; k < a.size(); ++k) difference |= static_cast<unsigned char>(a[k] ^ b[k]);
    return difference == 0;
}

bool token_character(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.' ||
           c == '~';
}

}  // namespace

bool TrustedHosts::host(const std::string& value) const { return std::find(hosts.begin(), hosts.end(), value) != hosts.end(); }
bool TrustedHosts::origin(const std::string& value) const { return value.rfind("http://", 0) == 0 && host(value.substr(7)); }

TrustedHosts trusted_hosts(const std::string& bound, int port) {
    std::vector<std::string> names{"127.0.0.1", "localhost", "[::1]"};
    if (bound == "0.0.0.0" || bound == "::" || bound == "[::]") {
        for (const std::string& address : interface_addresses()) names.push_back(address);
    } else {
        names.push_back(bracketed(bound));
    }
    TrustedHosts trusted;
    for (const std::string& name : names) {
        trusted.hosts.push_back(fmt::format("{}:{}", name, port));
        if (port == 80) trusted.hosts.push_back(name);  // a browser leaves out the default port
    }
    return trusted;
}

const HttpHeaders& security_headers() {
    static const HttpHeaders headers{
        {"Content-Security-Policy",
         "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src 'self' data: blob:; "
         "connect-src 'self'; frame-src 'self'; frame-ancestors 'self'; base-uri 'none'; form-action 'self'"},
        {"X-Frame-Options", "SAMEORIGIN"},
        {"X-Content-Type-Options", "nosniff"},
        {"Referrer-Policy", "no-referrer"},
        {"Cache-Control", "no-store"}};
    return headers;
}

std::string access_token(const std::string& token_file, const std::string& host) {
    if (!token_file.empty()) {
        std::string token = read_text_file(token_file);
        token = token.substr(0, token.find('\n'));
        if (!token.empty() && token.back() == '\r') token.pop_back();
        if (token.size() < 16 || token.size() > 256 || !std::all_of(token.begin(), token.end(), token_character))
            throw InputError(
                fmt::format("{}: an access token is one line of 16 to 256 characters of A-Z a-z 0-9 - _ . ~", token_file));
        return token;
    }
    if (loopback_host(host)) return {};
    std::array<unsigned char, 16> random{};
    if (getrandom(random.data(), random.size(), 0) != static_cast<ssize_t>(random.size()))
        throw InputError("serve: the system gave no random bytes for an access token; give one with --token-file");
    std::string token;
    for (unsigned char byte : random) token += fmt::format("{:02x}", byte);
    return token;
}

TokenCarried carried_token(const HttpRequest& req, const std::string& token) {
    const std::string authorization = req.header("Authorization");
    if (authorization.rfind("Bearer ", 0) == 0 && same_secret(authorization.substr(7), token)) return TokenCarried::Header;
    const std::string cookies = req.header("Cookie");
    for (std::size_t at = 0; at < cookies.size();) {
        const std::size_t end = std::min(cookies.find(';', at), cookies.size());
        std::string pair = cookies.substr(at, end - at);
        pair.erase(0, pair.find_first_not_of(' '));
        if (pair.rfind("asmplan_token=", 0) == 0 && same_secret(pair.substr(14), token)) return TokenCarried::Cookie;
        at = end + 1;
    }
    if (req.has_param("token") && same_secret(req.param("token"), token)) return TokenCarried::Query;
    return TokenCarried::None;
}

std::string token_cookie(const std::string& token) {
    return fmt::format("asmplan_token={}; Path=/; HttpOnly; SameSite=Strict", token);
}

Screening screen_request(const HttpRequest& req, const TrustedHosts& trusted, const std::string& token) {
    Screening out;
    if (!trusted.host(req.header("Host"))) {
        out.status = 421;
        out.message = "this server answers only to the address it listens on and to localhost";
        return out;
    }
    if (!token.empty()) {
        const TokenCarried carried = carried_token(req, token);
        if (carried == TokenCarried::None) {
            out.status = 401;
            out.message =
                "this server needs its access token: open the address with ?token= that it printed when it started, or send "
                "Authorization: Bearer TOKEN (docs/serve.md)";
            out.headers.emplace_back("WWW-Authenticate", "Bearer");
            return out;
        }
        if (carried == TokenCarried::Query) out.headers.emplace_back("Set-Cookie", token_cookie(token));
    }
    // A browser names the page a script's request comes from (any write, any cross-origin
    // fetch): another site's is refused whatever it asks, so that a read is not even answered.
    if (req.has_header("Origin") && !trusted.origin(req.header("Origin"))) {
        out.status = 403;
        out.message = req.method == "GET" || req.method == "HEAD" ? "a request from another site's page is refused"
                                                                  : "a write from another site's page is refused";
        return out;
    }
    if (req.method != "GET" && req.method != "HEAD") {
        if (req.header("Content-Type").rfind("application/json", 0) != 0) {
            out.status = 415;
            out.message = "a write must be sent as application/json";
            return out;
        }
    }
    return out;
}

}  // namespace asmplan
