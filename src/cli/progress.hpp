// SPDX-License-Identifier: Apache-2.0
// A progress bar with the best cost so far, on a terminal only, and only for work that lasts
// longer than a second; silent under --json, --quiet or when stderr is not a terminal.
#pragma once

#include <algorithm>
#include <cmath>
#include <chrono>
#include <mutex>
#include <ostream>
#include <string>

#include <fmt/format.h>

namespace asmplan {

class ProgressBar {
public:
    ProgressBar(std::ostream& out, bool enabled) : out_(out), enabled_(enabled) {}
    ~ProgressBar() { finish(); }

    void update(double fraction, const std::string& best) {
        if (!enabled_) return;
        std::lock_guard<std::mutex> lock(mutex_);
        const auto now = std::chrono::steady_clock::now();
        if (now - started_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100)) return;
        last_ = now;
        if (fraction < 0) {  // no known end: a count instead of a bar
            out_ << fmt::format("\r{}  best {}", best_label_, best) << std::flush;
        } else {
            const int width = 30;
            const int filled = static_cast<int>(std::lround(std::min(1.0, fraction) * width));
            out_ << fmt::format("\r[{}{}] {:3.0f}%  best {}", std::string(static_cast<std::size_t>(filled), '#'),
                                std::string(static_cast<std::size_t>(width - filled), '.'), 100 * fraction, best)
                 << std::flush;
        }
        drawn_ = true;
    }
    void set_label(std::string label) { best_label_ = std::move(label); }
    void finish() {
        std::lock_guard<std::mutex> lock(mutex_);
        if (drawn_) out_ << "\r" << std::string(70, ' ') << "\r" << std::flush;
        drawn_ = false;
    }

private:
    std::ostream& out_;
    bool enabled_;
    bool drawn_ = false;
    std::string best_label_ = "working";
    std::mutex mutex_;
    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point last_{};
};

}  // namespace asmplan
