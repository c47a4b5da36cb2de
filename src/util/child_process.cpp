// SPDX-License-Identifier: Apache-2.0
#include "util/child_process.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "util/errors.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define ASMPLAN_SANITIZED_MEMORY 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ASMPLAN_SANITIZED_MEMORY 1
#endif

namespace asmplan {

namespace {

bool write_all(int fd, const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

[[noreturn]] void child(int fd, const std::function<std::string()>& work, const ChildLimits& limits) {
    // The user's Ctrl-C ends the child; the caller's handlers (the CLI's, Python's) are not its.
    for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(s, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    if (child_memory_limit_applies()) {
        const rlimit memory{limits.memory_bytes, limits.memory_bytes};
        setrlimit(RLIMIT_AS, &memory);
    }
    std::string message;
    try {
        message = "R" + work();
    } catch (const ParseError& e) {
        message = std::string("EP") + e.what();
    } catch (const ValidationError& e) {
        message = std::string("EV") + e.what();
    } catch (const IoError& e) {
        message = std::string("EI") + e.what();
    } catch (const UsageError& e) {
        message = std::string("EU") + e.what();
    } catch (const InputError& e) {
        message = std::string("EN") + e.what();
    } catch (const std::bad_alloc&) {
        message = "EXran out of its memory";
    } catch (const std::exception& e) {
        message = std::string("EXfailed: ") + e.what();
    } catch (...) {
        message = "EXfailed with an exception that is not a std::exception";
    }
    // _exit: no destructor, atexit handler or stdio buffer of the caller's runs twice.
    _exit(write_all(fd, message.data(), message.size()) ? 0 : 3);
}

std::string describe_signal(int s) {
    const char* name = sigabbrev_np(s);
    const char* what = s == SIGSEGV || s == SIGBUS ? " (a memory fault)"
                       : s == SIGKILL              ? " (killed, perhaps for memory)"
                       : s == SIGABRT              ? " (aborted)"
                                                   : "";
    return fmt::format("was ended by SIG{}{}", name ? name : std::to_string(s), what);
}

}  // namespace

bool child_memory_limit_applies() {
#ifdef ASMPLAN_SANITIZED_MEMORY
    return false;
#else
    return true;
#endif
}

ChildOutcome run_in_child(const std::function<std::string()>& work, const ChildLimits& limits, const std::string& what) {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0)
        throw IoError(fmt::format("cannot make a pipe for a child process: {}", std::strerror(errno)));
    const pid_t pid = fork();
    if (pid < 0) {
        const int error = errno;
        close(fds[0]);
        close(fds[1]);
        throw IoError(fmt::format("cannot start a child process: {}", std::strerror(error)));
    }
    if (pid == 0) {
        close(fds[0]);
        child(fds[1], work, limits);
    }
    close(fds[1]);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limits.seconds);
    std::string received;
    bool timed_out = false;
    bool stopped = false;
    char buffer[1 << 16];
    while (true) {
        if (limits.stop && limits.stop->load()) {
            stopped = true;
            break;
        }
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
        if (left <= 0) {
            timed_out = true;
            break;
        }
        pollfd p{fds[0], POLLIN, 0};
        const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left, limits.stop ? 50 : 1000)));
        if (ready < 0 && errno != EINTR) break;
        if (ready <= 0) continue;
        const ssize_t n = read(fds[0], buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        received.append(buffer, static_cast<std::size_t>(n));
    }
    close(fds[0]);
    if (timed_out || stopped) kill(pid, SIGKILL);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    if (stopped) throw IoError(fmt::format("{}: interrupted", what));
    ChildOutcome out;
    if (timed_out) {
        out.failure = fmt::format("ran past its {:g} s", limits.seconds);
        return out;
    }
    if (WIFSIGNALED(status)) {
        const int s = WTERMSIG(status);
        if (s == SIGINT || s == SIGTERM) throw IoError(fmt::format("{}: interrupted (SIG{})", what, sigabbrev_np(s)));
        out.failure = describe_signal(s);
        return out;
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || received.empty()) {
        out.failure = fmt::format("ended with status {} without an answer", WIFEXITED(status) ? WEXITSTATUS(status) : -1);
        return out;
    }
    if (received[0] == 'R') {
        out.answered = true;
        out.answer = received.substr(1);
        return out;
    }
    const std::string message = received.size() > 2 ? received.substr(2) : std::string();
    switch (received.size() > 1 ? received[1] : 'X') {
        case 'P': throw ParseError(message);
        case 'V': throw ValidationError(message);
        case 'I': throw IoError(message);
        case 'U': throw UsageError(message);
        case 'N': throw InputError(message);
        default: out.failure = message; return out;
    }
}

}  // namespace asmplan
