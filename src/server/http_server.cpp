// SPDX-License-Identifier: Apache-2.0
// An event loop over poll(2) in the manner of the classic single-threaded servers (one
// readiness loop for every socket, workers only for the handlers' work). Each connection is in
// one phase: reading a request under its deadline, waiting for a worker, writing the answer, or
// draining after a refusal (the write side shut, the client's unread bytes read and dropped for
// a moment, so that closing does not reset the connection before the client reads the answer).
#include "server/http_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "util/errors.hpp"

namespace asmplan {

namespace {

using Clock = std::chrono::steady_clock;

struct Connection {
    enum class Phase { Reading, Working, Writing, Draining };
    int fd = -1;
    std::string remote;
    RequestReader reader;
    Phase phase = Phase::Reading;
    Clock::time_point deadline;
    bool request_started = false;  // the deadline is the request's, not the idle one
    std::string out;
    std::size_t written = 0;
    bool close_after = false;
    std::size_t served = 0;
    std::size_t drained = 0;
};

struct Work {
    std::uint64_t connection = 0;
    HttpRequest request;
};

struct Done {
    std::uint64_t connection = 0;
    HttpResponse response;
    bool head = false;
    bool keep_alive = false;
};

// The complete requests and their answers, between the connection thread and the workers.
class WorkQueue {
public:
    explicit WorkQueue(int wake) : wake_(wake) {}

    bool push(Work work, std::size_t most) {
        std::lock_guard lock(mutex_);
        if (queued_.size() >= most) return false;
        queued_.push_back(std::move(work));
        ready_.notify_one();
        return true;
    }
    bool pop(Work& work) {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return stopping_ || !queued_.empty(); });
        if (stopping_) return false;
        work = std::move(queued_.front());
        queued_.pop_front();
        return true;
    }
    void finish(Done done) {
        {
            std::lock_guard lock(mutex_);
            finished_.push_back(std::move(done));
        }
        const std::uint64_t one = 1;
        [[maybe_unused]] const ssize_t n = ::write(wake_, &one, sizeof one);
    }
    std::deque<Done> take_finished() {
        std::lock_guard lock(mutex_);
        return std::exchange(finished_, {});
    }
    void stop() {
        std::lock_guard lock(mutex_);
        stopping_ = true;
        ready_.notify_all();
    }

private:
    int wake_;
    std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<Work> queued_;
    std::deque<Done> finished_;
    bool stopping_ = false;
};

class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor() {
        if (fd_ >= 0) ::close(fd_);
    }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    int get() const { return fd_; }

private:
    int fd_;
};

std::string peer_address(const sockaddr_storage& address) {
    std::array<char, NI_MAXHOST> host{};
    if (getnameinfo(reinterpret_cast<const sockaddr*>(&address), sizeof address, host.data(), host.size(), nullptr, 0,
                    NI_NUMERICHOST) != 0)
        return "?";
    return host.data();
}

int milliseconds_until(Clock::time_point when, Clock::time_point now) {
    if (when <= now) return 0;
    return static_cast<int>(
        std::min<std::int64_t>(1000, std::chrono::duration_cast<std::chrono::milliseconds>(when - now).count() + 1));
}

}  // namespace

HttpServer::HttpServer(HttpServerOptions options) : options_(std::move(options)) {
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
    std::string host = options_.host;
    if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
    addrinfo* found = nullptr;
    const std::string port = std::to_string(options_.port);
    if (getaddrinfo(host.c_str(), port.c_str(), &hints, &found) != 0 || !found)
        throw InputError(
            fmt::format("serve: cannot listen on {}:{} (not an address of this machine)", options_.host, options_.port));
    for (addrinfo* a = found; a && listener_ < 0; a = a->ai_next) {
        const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
        if (fd < 0) continue;
        const int yes = 1;
        setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
        if (::bind(fd, a->ai_addr, a->ai_addrlen) == 0 && ::listen(fd, 128) == 0) {
            listener_ = fd;
        } else {
            ::close(fd);
        }
    }
    freeaddrinfo(found);
    if (listener_ < 0)
        throw InputError(fmt::format("serve: cannot listen on {}:{} (in use, or not an address of this machine)", options_.host,
                                     options_.port));
    sockaddr_storage bound{};
    socklen_t size = sizeof bound;
    getsockname(listener_, reinterpret_cast<sockaddr*>(&bound), &size);
    port_ = ntohs(bound.ss_family == AF_INET6 ? reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port
                                              : reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
}

HttpServer::~HttpServer() {
    if (listener_ >= 0) ::close(listener_);
}

void HttpServer::run(const HttpHandler& handler, const HttpRefusal& refusal, const HttpLogger& logger,
                     const sigset_t& stop_signals) {
    const FileDescriptor signals(signalfd(-1, &stop_signals, SFD_NONBLOCK | SFD_CLOEXEC));
    const FileDescriptor wake(eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC));
    if (signals.get() < 0 || wake.get() < 0) throw IoError("serve: the system gave no signal or event descriptor");
    WorkQueue queue(wake.get());

    const auto with_defaults = [&](HttpResponse& response) {
        for (const auto& header : options_.default_headers)
            if (std::none_of(response.headers.begin(), response.headers.end(),
                             [&](const auto& h) { return h.first == header.first; }))
                response.headers.push_back(header);
    };

    std::vector<std::thread> workers;
    struct JoinWorkers {
        WorkQueue& queue;
        std::vector<std::thread>& workers;
        ~JoinWorkers() {
            queue.stop();
            for (auto& w : workers) w.join();
        }
    } join_workers{queue, workers};
    for (int k = 0; k < options_.workers; ++k)
        workers.emplace_back([&] {
            Work work;
            while (queue.pop(work)) {
                Done done;
                done.connection = work.connection;
                done.head = work.request.method == "HEAD";
                done.keep_alive = work.request.keep_alive();
                try {
                    handler(work.request, done.response);
                } catch (const std::exception&) {
                    // The handler's own errors are answered by it; what escapes is the server's fault
                    // and its text stays in the server.
                    done.response = refusal(500, "the server failed on this request");
                }
                with_defaults(done.response);
                logger(work.request, done.response);
                queue.finish(std::move(done));
            }
        });

    std::map<std::uint64_t, Connection> connections;
    std::uint64_t last_id = 0;
    const auto close_connection = [&](std::map<std::uint64_t, Connection>::iterator it) {
        ::close(it->second.fd);
        return connections.erase(it);
    };
    const auto answer = [&](Connection& c, HttpResponse response, bool head, bool keep_alive) {
        with_defaults(response);
        c.close_after = !keep_alive || c.served + 1 >= options_.max_requests_per_connection;
        c.out = serialize_response(response, !head, !c.close_after);
        c.written = 0;
        c.phase = Connection::Phase::Writing;
        c.deadline = Clock::now() + options_.write_deadline;
    };
    const auto refuse = [&](Connection& c, int status, const std::string& message) {
        HttpResponse response = refusal(status, message);
        HttpRequest unread;
        unread.remote_addr = c.remote;
        unread.method = "-";
        unread.target = "-";
        with_defaults(response);
        logger(unread, response);
        answer(c, std::move(response), false, false);
    };
    // A complete request goes to a worker, or is answered 503 when too many wait.
    const auto dispatch = [&](std::uint64_t id, Connection& c) {
        HttpRequest request = c.reader.take();
        request.remote_addr = c.remote;
        c.phase = Connection::Phase::Working;
        c.request_started = false;
        if (!queue.push(Work{id, std::move(request)}, options_.max_queued))
            refuse(c, 503, "the server has too many requests waiting; try again");
    };
    const auto after_bytes = [&](std::uint64_t id, Connection& c, RequestReader::State state) {
        if (state == RequestReader::State::Complete) dispatch(id, c);
        else if (state == RequestReader::State::Refused) refuse(c, c.reader.refusal_status(), c.reader.refusal_message());
        else if (c.reader.started() && !c.request_started) {
            c.request_started = true;
            c.deadline = Clock::now() + options_.request_deadline;
        }
    };

    std::vector<pollfd> polled;
    std::vector<std::uint64_t> polled_ids;
    std::array<char, 16 * 1024> buffer{};
    for (;;) {
        polled.assign({pollfd{signals.get(), POLLIN, 0}, pollfd{wake.get(), POLLIN, 0}, pollfd{listener_, POLLIN, 0}});
        polled_ids.assign(3, 0);
        Clock::time_point now = Clock::now();
        int timeout = 1000;
        for (auto& [id, c] : connections) {
            short events = 0;
            if (c.phase == Connection::Phase::Reading || c.phase == Connection::Phase::Draining) events = POLLIN;
            if (c.phase == Connection::Phase::Writing) events = POLLOUT;
            if (c.phase != Connection::Phase::Working) timeout = std::min(timeout, milliseconds_until(c.deadline, now));
            if (events == 0) continue;
            polled.push_back(pollfd{c.fd, events, 0});
            polled_ids.push_back(id);
        }
        if (::poll(polled.data(), polled.size(), timeout) < 0 && errno != EINTR) throw IoError("serve: poll failed");
        if (polled[0].revents) {
            // SIGINT or SIGTERM: stop now, whatever the clients do. Taken, so that it does not end
            // the process once the caller unblocks it again.
            signalfd_siginfo taken{};
            [[maybe_unused]] const ssize_t n = ::read(signals.get(), &taken, sizeof taken);
            break;
        }
        now = Clock::now();

        if (polled[1].revents) {
            std::uint64_t count = 0;
            [[maybe_unused]] const ssize_t n = ::read(wake.get(), &count, sizeof count);
            for (Done& done : queue.take_finished()) {
                const auto it = connections.find(done.connection);
                if (it == connections.end()) continue;
                answer(it->second, std::move(done.response), done.head, done.keep_alive);
            }
        }
        if (polled[2].revents) {
            // A few at a time, so that a flood of connections does not starve the others.
            for (int k = 0; k < 32; ++k) {
                sockaddr_storage address{};
                socklen_t size = sizeof address;
                const int fd = ::accept4(listener_, reinterpret_cast<sockaddr*>(&address), &size, SOCK_NONBLOCK | SOCK_CLOEXEC);
                if (fd < 0) break;
                Connection c;
                c.fd = fd;
                c.remote = peer_address(address);
                c.reader = RequestReader(options_.limits);
                c.deadline = now + options_.idle_timeout;
                const std::uint64_t id = ++last_id;
                auto& placed = connections.emplace(id, std::move(c)).first->second;
                if (connections.size() > options_.max_connections)
                    refuse(placed, 503, "the server has too many connections open; try again");
            }
        }
        for (std::size_t k = 3; k < polled.size(); ++k) {
            if (!polled[k].revents) continue;
            const auto it = connections.find(polled_ids[k]);
            if (it == connections.end()) continue;
            Connection& c = it->second;
            if (c.phase == Connection::Phase::Reading) {
                const ssize_t n = ::recv(c.fd, buffer.data(), buffer.size(), 0);
                if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
                    close_connection(it);
                    continue;
                }
                if (n > 0) after_bytes(it->first, c, c.reader.feed(std::string_view(buffer.data(), static_cast<std::size_t>(n))));
            } else if (c.phase == Connection::Phase::Writing) {
                const ssize_t n = ::send(c.fd, c.out.data() + c.written, c.out.size() - c.written, MSG_NOSIGNAL);
                if (n < 0 && errno != EAGAIN && errno != EINTR) {
                    close_connection(it);
                    continue;
                }
                if (n > 0) c.written += static_cast<std::size_t>(n);
                if (c.written < c.out.size()) continue;
                ++c.served;
                c.out.clear();
                if (c.close_after) {
                    ::shutdown(c.fd, SHUT_WR);
                    c.phase = Connection::Phase::Draining;
                    c.deadline = now + std::chrono::milliseconds(2000);
                    continue;
                }
                c.phase = Connection::Phase::Reading;
                c.deadline = now + options_.idle_timeout;
                // A request that came with the last one (pipelined) is read from what is held.
                after_bytes(it->first, c, c.reader.feed({}));
            } else if (c.phase == Connection::Phase::Draining) {
                const ssize_t n = ::recv(c.fd, buffer.data(), buffer.size(), 0);
                if (n > 0) c.drained += static_cast<std::size_t>(n);
                if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR) || c.drained > 1024 * 1024) close_connection(it);
            }
        }
        // Deadlines: a request that has not arrived whole is answered 408; an idle connection, an
        // answer not taken and a drain that lasts are closed.
        now = Clock::now();
        for (auto it = connections.begin(); it != connections.end();) {
            Connection& c = it->second;
            if (c.phase == Connection::Phase::Working || c.deadline > now) {
                ++it;
                continue;
            }
            if (c.phase == Connection::Phase::Reading && c.request_started) {
                refuse(c, 408,
                       fmt::format("the request did not arrive whole within {} s",
                                   std::chrono::duration_cast<std::chrono::seconds>(options_.request_deadline).count()));
                ++it;
                continue;
            }
            it = close_connection(it);
        }
    }
    for (auto it = connections.begin(); it != connections.end();) it = close_connection(it);
}

}  // namespace asmplan
