// SPDX-License-Identifier: Apache-2.0
// A scoped lock that locks only when asked: a structure that threads share sometimes (the branch
// and bound's memo with --threads) pays nothing for its locks when one thread has it.
#pragma once

#include <mutex>

namespace asmplan {

class OptionalLock {
public:
    OptionalLock(std::mutex& mutex, bool active) : mutex_(active ? &mutex : nullptr) {
        if (mutex_) mutex_->lock();
    }
    ~OptionalLock() {
        if (mutex_) mutex_->unlock();
    }
    OptionalLock(const OptionalLock&) = delete;
    OptionalLock& operator=(const OptionalLock&) = delete;

private:
    std::mutex* mutex_;
};

}  // namespace asmplan
