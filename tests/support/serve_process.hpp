// SPDX-License-Identifier: Apache-2.0
// The real `asmplan serve` started as a process on a free port, its stdout and stderr in a log
// file, and where it listens read from the line it prints first.
#pragma once

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fcntl.h>
#include <string>
#include <thread>
#include <vector>

#include "binary_dir.hpp"
#include "paths.hpp"

extern char** environ;

namespace asmplan::testing {

struct ServeProcess {
    pid_t pid = -1;
    std::string log, host;
    int port = 0;

    // Starts `asmplan serve ARGS`; false (with the log to say why) when no "serving" line came.
    bool start(std::vector<std::string> args, const std::string& log_path) {
        log = log_path;
        const std::string program = binary_dir() + "/asmplan";
        args.insert(args.begin(), {program, "serve"});
        posix_spawn_file_actions_t files;
        posix_spawn_file_actions_init(&files);
        posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&files, 1, 2);
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        const int spawned = posix_spawn(&pid, program.c_str(), &files, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&files);
        if (spawned != 0) return false;
        for (int k = 0; k < 200; ++k) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            const std::string text = file_text(log);
            const auto at = text.find("serving http://");
            if (at == std::string::npos || text.find('\n', at) == std::string::npos) continue;
            const std::string url = text.substr(at + 8, text.find(' ', at + 8) - at - 8);  // http://HOST:PORT/
            const auto colon = url.rfind(':');
            host = url.substr(7, colon - 7);
            port = std::stoi(url.substr(colon + 1));
            return true;
        }
        return false;
    }
    void stop() {
        if (pid <= 0) return;
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
        pid = -1;
    }
    ~ServeProcess() { stop(); }
};

}  // namespace asmplan::testing
