// SPDX-License-Identifier: Apache-2.0
#include "report/graphviz.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "util/errors.hpp"

extern char** environ;

namespace asmplan {

std::optional<std::string> find_graphviz() {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path && *path ? path : "/usr/local/bin:/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        if (dir.empty()) continue;
        const std::string candidate = dir + "/dot";
        struct stat st{};
        if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return std::nullopt;
}

std::string dot_quoted(const std::string& text) {
    std::string out;
    for (unsigned char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c < 0x20 || c == 0x7f) {
            out += ' ';
        } else {
            out += static_cast<char>(c);
        }
    }
    return out;
}

std::string run_graphviz(const std::string& dot, double seconds) {
    const auto program = find_graphviz();
    if (!program) throw IoError("graphviz `dot` is not installed (Debian package graphviz)");
    int in[2], out[2];
    if (::pipe2(in, O_CLOEXEC) != 0) throw IoError(fmt::format("cannot run graphviz: {}", std::strerror(errno)));
    if (::pipe2(out, O_CLOEXEC) != 0) {
        ::close(in[0]);
        ::close(in[1]);
        throw IoError(fmt::format("cannot run graphviz: {}", std::strerror(errno)));
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    std::vector<std::string> args{*program, "-Tsvg"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int spawned = ::posix_spawn(&pid, program->c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(in[0]);
    ::close(out[1]);
    if (spawned != 0) {
        ::close(in[1]);
        ::close(out[0]);
        throw IoError(fmt::format("cannot run graphviz `dot`: {}", std::strerror(spawned)));
    }
    // Feed and drain at once, so neither side can block the other on a full pipe.
    std::string svg;
    std::size_t written = 0;
    bool writing = true, timed_out = false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    ::fcntl(in[1], F_SETFL, O_NONBLOCK);
    // A `dot` that exits early must not kill this process through SIGPIPE.
    const auto previous_sigpipe = ::signal(SIGPIPE, SIG_IGN);
    if (dot.empty()) {
        ::close(in[1]);
        writing = false;
    }
    for (;;) {
        pollfd fds[2] = {{out[0], POLLIN, 0}, {writing ? in[1] : -1, POLLOUT, 0}};
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
        if (left <= 0) {
            timed_out = true;
            break;
        }
        if (::poll(fds, 2, static_cast<int>(left)) < 0 && errno != EINTR) break;
        if (writing && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
            const ssize_t n = ::write(in[1], dot.data() + written, dot.size() - written);
            if (n > 0) written += static_cast<std::size_t>(n);
            if (n < 0 && errno != EAGAIN && errno != EINTR) written = dot.size();
            if (written == dot.size()) {
                ::close(in[1]);
                writing = false;
            }
        }
        if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
            char buffer[65536];
            const ssize_t n = ::read(out[0], buffer, sizeof buffer);
            if (n > 0) svg.append(buffer, static_cast<std::size_t>(n));
            else if (n == 0 || errno != EINTR) break;
        }
    }
    if (writing) ::close(in[1]);
    ::close(out[0]);
    ::signal(SIGPIPE, previous_sigpipe);
    if (timed_out) ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (timed_out) throw IoError(fmt::format("graphviz `dot` took longer than {} s", seconds));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw IoError("graphviz `dot` failed on the generated graph");
    return svg;
}

}  // namespace asmplan
