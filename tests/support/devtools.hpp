// SPDX-License-Identifier: Apache-2.0
// Headless Chromium driven through the Chrome DevTools Protocol over a pipe
// (--remote-debugging-pipe: JSON messages ended by NUL, the browser reading fd 3 and writing
// fd 4), for tests that must ask a laid-out page about itself: element boxes at a given viewport
// width, the DOM after its scripts ran. No shell, no port, no WebSocket. Every wait is bounded.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

extern char** environ;

namespace asmplan::testing {

class DevToolsBrowser {
public:
    // `profile` is a folder of the test's own; the browser's log goes to `log`; `flags` are
    // Chromium's own (--host-resolver-rules=...).
    DevToolsBrowser(const std::string& profile, const std::string& log, const std::vector<std::string>& flags = {}) {
        int to_browser[2], from_browser[2];
        if (::pipe2(to_browser, O_CLOEXEC) != 0 || ::pipe2(from_browser, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
        posix_spawn_file_actions_t files;
        posix_spawn_file_actions_init(&files);
        posix_spawn_file_actions_adddup2(&files, to_browser[0], 3);
        posix_spawn_file_actions_adddup2(&files, from_browser[1], 4);
        posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&files, 1, 2);
        std::vector<std::string> args{"chromium",
                                      "--headless",
                                      "--no-sandbox",
                                      "--disable-gpu",
                                      "--disable-dev-shm-usage",
                                      "--hide-scrollbars",
                                      "--remote-debugging-pipe",
                                      "--user-data-dir=" + profile};
        args.insert(args.end(), flags.begin(), flags.end());
        args.emplace_back("about:blank");
        std::vector<char*> argv;
        argv.reserve(args.size() + 1);
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        const int spawned = ::posix_spawnp(&pid_, "chromium", &files, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&files);
        ::close(to_browser[0]);
        ::close(from_browser[1]);
        write_ = to_browser[1];
        read_ = from_browser[0];
        if (spawned != 0) throw std::runtime_error("chromium could not be started");
    }
    ~DevToolsBrowser() {
        try {
            call("Browser.close");
        } catch (const std::exception&) {
            // A browser that does not answer is killed below.
        }
        ::close(write_);
        ::close(read_);
        for (int k = 0; k < 100; ++k) {
            if (::waitpid(pid_, nullptr, WNOHANG) == pid_) return;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
    }
    DevToolsBrowser(const DevToolsBrowser&) = delete;
    DevToolsBrowser& operator=(const DevToolsBrowser&) = delete;

    // One command and its result; events that come before it are skipped. Throws on an error
    // answer or after `seconds` without one.
    nlohmann::json call(const std::string& method, const nlohmann::json& params = nlohmann::json::object(),
                        const std::string& session = "", double seconds = 60) {
        const int id = ++last_id_;
        nlohmann::json message{{"id", id}, {"method", method}, {"params", params}};
        if (!session.empty()) message["sessionId"] = session;
        const std::string text = message.dump() + std::string(1, '\0');
        for (std::size_t sent = 0; sent < text.size();) {
            const ssize_t n = ::write(write_, text.data() + sent, text.size() - sent);
            if (n <= 0) throw std::runtime_error("the browser closed its pipe");
            sent += static_cast<std::size_t>(n);
        }
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                                     std::chrono::duration<double>(seconds));
        for (;;) {
            const nlohmann::json answer = next_message(deadline, method);
            if (!answer.contains("id") || answer["id"] != id) continue;
            if (answer.contains("error")) throw std::runtime_error(method + ": " + answer["error"].dump());
            return answer.value("result", nlohmann::json::object());
        }
    }

    // A new page of `width` x `height` CSS pixels, attached; returns its session.
    std::string open_page(int width, int height) {
        const std::string target = call("Target.createTarget", {{"url", "about:blank"}})["targetId"];
        const std::string session = call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}})["sessionId"];
        call("Emulation.setDeviceMetricsOverride",
             {{"width", width}, {"height", height}, {"deviceScaleFactor", 1}, {"mobile", width < 600}}, session);
        return session;
    }

    // The value of a JavaScript expression in the page (promises awaited).
    nlohmann::json evaluate(const std::string& session, const std::string& expression) {
        const nlohmann::json r =
            call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}, {"awaitPromise", true}}, session);
        if (r.contains("exceptionDetails")) throw std::runtime_error("page script failed: " + r["exceptionDetails"].dump());
        return r["result"].value("value", nlohmann::json());
    }

    // Navigates and waits, up to `seconds`, until `condition` (an expression) is true.
    bool navigate_until(const std::string& session, const std::string& url, const std::string& condition, double seconds = 60) {
        call("Page.navigate", {{"url", url}}, session);
        return wait_until(session, condition, seconds);
    }
    // Whether `condition` became true within `seconds`, asked every 100 ms.
    bool wait_until(const std::string& session, const std::string& condition, double seconds = 30) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (std::chrono::steady_clock::now() < deadline) {
            try {
                if (evaluate(session, "Boolean(" + condition + ")").get<bool>()) return true;
            } catch (const std::runtime_error&) {
                // The page is between documents, or the frame not loaded yet.
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        return false;
    }

private:
    nlohmann::json next_message(std::chrono::steady_clock::time_point deadline, const std::string& waiting_for) {
        for (;;) {
            const auto end = buffer_.find('\0');
            if (end != std::string::npos) {
                const std::string text = buffer_.substr(0, end);
                buffer_.erase(0, end + 1);
                return nlohmann::json::parse(text);
            }
            const auto left =
                std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
            if (left <= 0) throw std::runtime_error("the browser did not answer " + waiting_for + " in time");
            pollfd p{read_, POLLIN, 0};
            if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
            char chunk[65536];
            const ssize_t n = ::read(read_, chunk, sizeof chunk);
            if (n <= 0) throw std::runtime_error("the browser closed its pipe while " + waiting_for + " was pending");
            buffer_.append(chunk, static_cast<std::size_t>(n));
        }
    }

    pid_t pid_ = -1;
    int write_ = -1, read_ = -1;
    int last_id_ = 0;
    std::string buffer_;
};

}  // namespace asmplan::testing
