// SPDX-License-Identifier: Apache-2.0
// What serve checks of a request before any route sees it, and sends with every answer: the
// Host and Origin it answers to (no DNS-rebinding page, no other site's form), the headers that
// keep other pages from framing or loading it, and the access token a server reachable from
// the network requires (docs/serve.md, "Who may use it").
#pragma once

#include "server/http_message.hpp"

#include <string>
#include <vector>

namespace asmplan {

// Which Host and Origin headers a request may carry: the address the server is bound to (every
// address of this machine for 0.0.0.0 or ::) and the loopback names, with its port.
struct TrustedHosts {
    std::vector<std::string> hosts;  // "127.0.0.1:8080", "localhost:8080", ...

    bool host(const std::string& value) const;
    bool origin(const std::string& value) const;
};
TrustedHosts trusted_hosts(const std::string& bound, int port);

// Sent with every answer: no other site may frame the pages, load them as scripts or styles, or
// make them fetch from anywhere but this server.
const HttpHeaders& security_headers();

// The token a request must carry: the first line of `token_file` when one is given (at least
// 16 characters of A-Z a-z 0-9 - _ . ~), else a new random one when `host` is not a loopback
// address, else none (""). Throws InputError naming the file for a bad one.
std::string access_token(const std::string& token_file, const std::string& host);

// How a request carried the token: an "Authorization: Bearer" header, the cookie a first visit
// with ?token= sets, or that query parameter; None when it did not (or carried another).
enum class TokenCarried { None, Header, Cookie, Query };
TokenCarried carried_token(const HttpRequest& req, const std::string& token);
// The cookie that keeps the token for the page's own requests: HttpOnly, SameSite=Strict.
std::string token_cookie(const std::string& token);

// What a whole request is refused with before any route sees it (status 0: it may go on), in
// this order: a foreign Host (421), no access token when one is needed (401), a request from
// another site's page (an Origin header not this server's: 403), a write not sent as JSON (415). `headers` go with the answer
// either way: the token's cookie on a first visit with ?token=, WWW-Authenticate with a 401.
struct Screening {
    int status = 0;
    std::string message;
    HttpHeaders headers;
};
Screening screen_request(const HttpRequest& req, const TrustedHosts& trusted, const std::string& token);

}  // namespace asmplan
