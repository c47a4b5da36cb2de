// SPDX-License-Identifier: Apache-2.0
// serve's request handling before any route (server/http_message.hpp, server/request_guards.hpp):
// the bytes of a connection fed whole and in the pieces the first byte chooses must give the same
// requests, and a refusal in both or neither (how a client's bytes were cut into packets may
// change which limit is met first, not whether one is), every request within the limits, and every screened request
// an answer whose head no request byte can split.
#include <cstdlib>

#include "fuzz_input.hpp"
#include "server/http_message.hpp"
#include "server/request_guards.hpp"

namespace {

struct Outcome {
    std::vector<asmplan::HttpRequest> requests;
    int refusal = 0;
};

Outcome read_all(const std::string& bytes, std::size_t piece) {
    asmplan::RequestReader reader;
    Outcome out;
    for (std::size_t at = 0; at < bytes.size() && out.refusal == 0; at += piece) {
        auto state = reader.feed(std::string_view(bytes).substr(at, piece));
        while (state == asmplan::RequestReader::State::Complete) {
            out.requests.push_back(reader.take());
            state = reader.feed({});
        }
        if (state == asmplan::RequestReader::State::Refused) out.refusal = reader.refusal_status();
    }
    return out;
}

bool same(const asmplan::HttpRequest& a, const asmplan::HttpRequest& b) {
    return a.method == b.method && a.target == b.target && a.path == b.path && a.headers == b.headers && a.params == b.params &&
           a.body == b.body;
}

}  // namespace

ASMPLAN_FUZZ_TARGET({
    if (text.empty()) return 0;
    const std::size_t piece = 1 + static_cast<unsigned char>(text[0]) % 64;
    const std::string bytes = text.substr(1);
    const Outcome whole = read_all(bytes, bytes.size() + 1);
    const Outcome pieces = read_all(bytes, piece);
    if ((whole.refusal == 0) != (pieces.refusal == 0) || whole.requests.size() != pieces.requests.size()) std::abort();
    static const asmplan::TrustedHosts trusted = asmplan::trusted_hosts("127.0.0.1", 8080);
    const asmplan::HttpLimits limits;
    for (std::size_t k = 0; k < whole.requests.size(); ++k) {
        const asmplan::HttpRequest& request = whole.requests[k];
        if (!same(request, pieces.requests[k])) std::abort();
        if (request.body.size() > limits.body_bytes || request.headers.size() > limits.header_count ||
            request.params.size() > limits.query_parameters || request.path.find('\0') != std::string::npos)
            std::abort();
        const asmplan::Screening screening = asmplan::screen_request(request, trusted, "fuzz-token-0123456789");
        asmplan::HttpResponse response;
        response.status = screening.status == 0 ? 200 : screening.status;
        response.headers = screening.headers;
        // A request's own bytes in an answer's header (as a redirect or a log would put them).
        response.set_header("X-Echo", request.target + request.header("Host"));
        const std::string head = asmplan::serialize_response(response, false, request.keep_alive());
        const std::size_t end = head.find("\r\n\r\n");
        if (end + 4 != head.size()) std::abort();
        for (std::size_t at = 0; (at = head.find('\n', at)) != std::string::npos; ++at)
            if (at == 0 || head[at - 1] != '\r') std::abort();
    }
})
