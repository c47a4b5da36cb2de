// SPDX-License-Identifier: Apache-2.0
#include "util/program.hpp"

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

#include "util/errors.hpp"

extern char** environ;

namespace asmplan {

namespace {

bool executable_file(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

// Our environment with the run's variables added or replacing ours.
std::vector<std::string> environment_for(const std::map<std::string, std::string>& extra) {
    std::vector<std::string> env;
    for (char** e = environ; e && *e; ++e) {
        const std::string entry(*e);
        const std::string name = entry.substr(0, entry.find('='));
        if (!extra.count(name)) env.push_back(entry);
    }
    for (const auto& [name, value] : extra) env.push_back(std::string(name).append("=").append(value));
    return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
    std::vector<char*> out;
    out.reserve(strings.size() + 1);
    for (auto& s : strings) out.push_back(s.data());
    out.push_back(nullptr);
    return out;
}

struct Pipe {
    int read = -1, write = -1;
    Pipe() {
        int fds[2];
        if (::pipe2(fds, O_CLOEXEC) != 0) throw IoError(fmt::format("cannot create a pipe: {}", std::strerror(errno)));
        read = fds[0];
        write = fds[1];
    }
    ~Pipe() {
        close_read();
        close_write();
    }
    Pipe(const Pipe&) = delete;
    Pipe& operator=(const Pipe&) = delete;
    void close_read() {
        if (read >= 0) ::close(read);
        read = -1;
    }
    void close_write() {
        if (write >= 0) ::close(write);
        write = -1;
    }
};

}  // namespace

std::optional<std::string> find_program(const std::string& name) {
    if (name.empty()) return std::nullopt;
    if (name.find('/') != std::string::npos) return executable_file(name) ? std::optional<std::string>(name) : std::nullopt;
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path && *path ? path : "/usr/local/bin:/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        if (dir.empty()) continue;
        const std::string candidate = std::string(dir).append("/").append(name);
        if (executable_file(candidate)) return candidate;
    }
    return std::nullopt;
}

ProgramOutcome run_program(const ProgramRun& run) {
    if (run.argv.empty()) throw IoError("no program to run");
    const std::string& program = run.argv.front();
    Pipe in, out, err;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in.read, STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, out.write, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, err.write, STDERR_FILENO);
    std::vector<std::string> args = run.argv;
    std::vector<std::string> env = environment_for(run.environment);
    std::vector<char*> argv = pointers(args), envp = pointers(env);
    // posix_spawn_file_actions_addchdir_np: glibc 2.29 and later (Debian 12 has 2.36).
    if (!run.working_directory.empty()) posix_spawn_file_actions_addchdir_np(&actions, run.working_directory.c_str());
    pid_t pid = 0;
    const int spawned = ::posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    in.close_read();
    out.close_write();
    err.close_write();
    if (spawned != 0) throw IoError(fmt::format("cannot run {}: {}", program, std::strerror(spawned)));

    // Feed and drain at once, so neither side can block the other on a full pipe.
    ProgramOutcome outcome;
    std::size_t written = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(run.seconds);
    ::fcntl(in.write, F_SETFL, O_NONBLOCK);
    // A program that exits before reading its input must not kill this process through SIGPIPE.
    const auto previous_sigpipe = ::signal(SIGPIPE, SIG_IGN);
    if (run.input.empty()) in.close_write();
    while (out.read >= 0 || err.read >= 0) {
        pollfd fds[3] = {{out.read, POLLIN, 0}, {err.read, POLLIN, 0}, {in.write, POLLOUT, 0}};
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
        if (left <= 0) {
            outcome.timed_out = true;
            break;
        }
        if (::poll(fds, 3, static_cast<int>(left)) < 0 && errno != EINTR) break;
        if (in.write >= 0 && (fds[2].revents & (POLLOUT | POLLERR | POLLHUP))) {
            const ssize_t n = ::write(in.write, run.input.data() + written, run.input.size() - written);
            if (n > 0) written += static_cast<std::size_t>(n);
            if ((n < 0 && errno != EAGAIN && errno != EINTR) || written == run.input.size()) in.close_write();
        }
        const std::pair<Pipe*, std::string*> readers[2] = {{&out, &outcome.output}, {&err, &outcome.error}};
        for (int k = 0; k < 2; ++k) {
            if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            char buffer[65536];
            const ssize_t n = ::read(readers[k].first->read, buffer, sizeof buffer);
            if (n > 0) readers[k].second->append(buffer, static_cast<std::size_t>(n));
            else if (n == 0 || errno != EINTR) readers[k].first->close_read();
        }
    }
    in.close_write();
    ::signal(SIGPIPE, previous_sigpipe);
    if (outcome.timed_out) ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    if (WIFEXITED(status) && !outcome.timed_out) outcome.exit_code = WEXITSTATUS(status);
    return outcome;
}

}  // namespace asmplan
