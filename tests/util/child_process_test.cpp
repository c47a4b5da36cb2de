// SPDX-License-Identifier: Apache-2.0
// util/child_process: an answer comes back whole; an input error keeps its class and message;
// a fault, a runaway and an allocation beyond the limit are failures of the child, and the
// caller carries on in its own state.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>
#include <vector>

#include "util/child_process.hpp"
#include "util/errors.hpp"

namespace asmplan {
namespace {

int touched_by_the_child = 0;

TEST(ChildProcess, TheAnswerComesBackWholeAndTheCallersStateIsItsOwn) {
    std::string big(3 << 20, 'x');  // more than a pipe holds at once
    big[12345] = '\0';
    const ChildOutcome out = run_in_child(
        [&] {
            touched_by_the_child = 1;
            return big;
        },
        {}, "test");
    ASSERT_TRUE(out.answered) << out.failure;
    EXPECT_EQ(out.answer, big);
    EXPECT_EQ(touched_by_the_child, 0);
}

TEST(ChildProcess, AnInputErrorKeepsItsClassAndMessage) {
    EXPECT_THROW(run_in_child([]() -> std::string { throw ValidationError("a.stp: part 'p' has no solid"); }, {}, "a.stp"),
                 ValidationError);
    try {
        run_in_child([]() -> std::string { throw ParseError("a.stp:3: bad"); }, {}, "a.stp");
        FAIL();
    } catch (const ParseError& e) {
        EXPECT_STREQ(e.what(), "a.stp:3: bad");
    }
}

TEST(ChildProcess, AFaultIsAFailureOfTheChildNotACrashOfTheCaller) {
    const ChildOutcome out = run_in_child(
        []() -> std::string {
            std::raise(SIGSEGV);
            return "not reached";
        },
        {}, "test");
    EXPECT_FALSE(out.answered);
    EXPECT_NE(out.failure.find("SIGSEGV"), std::string::npos) << out.failure;
    const ChildOutcome aborted = run_in_child([]() -> std::string { std::abort(); }, {}, "test");
    EXPECT_NE(aborted.failure.find("SIGABRT"), std::string::npos) << aborted.failure;
}

TEST(ChildProcess, ARunawayIsStoppedAtItsTimeLimit) {
    ChildLimits limits;
    limits.seconds = 0.3;
    const ChildOutcome out = run_in_child(
        []() -> std::string {
            while (true) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        },
        limits, "test");
    EXPECT_FALSE(out.answered);
    EXPECT_EQ(out.failure, "ran past its 0.3 s");
}

// What Python's Ctrl-C does to an import: the flag is raised from another thread, the child is
// killed at once (not at its time limit) and the call says it was interrupted.
TEST(ChildProcess, AStopRequestKillsTheChildAndSaysSo) {
    std::atomic<bool> stop{false};
    ChildLimits limits;
    limits.seconds = 60;
    limits.stop = &stop;
    std::thread raiser([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        stop = true;
    });
    const auto start = std::chrono::steady_clock::now();
    try {
        run_in_child(
            []() -> std::string {
                while (true) std::this_thread::sleep_for(std::chrono::milliseconds(10));
            },
            limits, "a.stp");
        ADD_FAILURE() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_STREQ(e.what(), "a.stp: interrupted");
    }
    raiser.join();
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0)
        << "stopped by the time limit, not the request";
}

TEST(ChildProcess, MemoryBeyondTheLimitIsRefusedToTheChild) {
    if (!child_memory_limit_applies())
        GTEST_SKIP() << "a sanitizer's shadow memory takes the address space: no limit in this build";
    ChildLimits limits;
    limits.memory_bytes = std::uint64_t{1} << 30;
    const ChildOutcome out = run_in_child(
        []() -> std::string {
            std::vector<char> too_much(std::size_t{2} << 30, 'x');
            return std::string(1, too_much.back());
        },
        limits, "test");
    EXPECT_FALSE(out.answered);
    EXPECT_EQ(out.failure, "ran out of its memory");
}

}  // namespace
}  // namespace asmplan
