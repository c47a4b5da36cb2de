// SPDX-License-Identifier: Apache-2.0
// What every fuzz target shares: the input as text, and the rule that a reader may refuse it
// only with an InputError (the usual message and exit 2) or, for a well-formed product that no
// sequence can satisfy (a cycle of precedences), a NoPlan (exit 1, with the reason); anything
// else escapes and libFuzzer reports it as a crash.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "util/errors.hpp"

// Variadic, so that a body with commas outside parentheses (declarations of several names) is
// one argument.
#define ASMPLAN_FUZZ_TARGET(...)                                                        \
    extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
        const std::string text(reinterpret_cast<const char*>(data), size);              \
        try {                                                                           \
            __VA_ARGS__                                                                 \
        } catch (const asmplan::InputError&) {                                          \
        } catch (const asmplan::NoPlan&) {}                                             \
        return 0;                                                                       \
    }
