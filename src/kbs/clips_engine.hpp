// SPDX-License-Identifier: Apache-2.0
// A small C++ wrapper around the CLIPS 6.30 C API (Debian libclips-dev): one environment per
// object, rule files loaded construct by construct so that an error names the .clp file and the
// line of the construct, facts asserted from text, selected facts read back by template.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "util/errors.hpp"

namespace asmplan {

// A rule file or a fact that CLIPS refused.
class RuleError : public InputError {
public:
    using InputError::InputError;
};

struct ClipsValue {
    enum class Kind { Symbol, String, Integer, Float, Multifield, Other };
    Kind kind = Kind::Other;
    std::string text;    // symbol or string contents
    double number = 0;   // integer or float
    std::vector<ClipsValue> items;
};

using ClipsFact = std::map<std::string, ClipsValue>;

class ClipsEngine {
public:
    ClipsEngine();
    ~ClipsEngine();
    ClipsEngine(const ClipsEngine&) = delete;
    ClipsEngine& operator=(const ClipsEngine&) = delete;

    void load_file(const std::string& path);
    void load_text(const std::string& text, const std::string& source);
    void reset();
    void assert_fact(const std::string& fact);
    long long run(long long limit = -1);
    // Every fact of `deftemplate` with the named slots.
    std::vector<ClipsFact> facts(const std::string& deftemplate, const std::vector<std::string>& slots);

    // The symbols a slot of a template allows (its allowed-symbols); empty when any is allowed.
    std::vector<std::string> allowed_symbols(const std::string& deftemplate, const std::string& slot);

    // A CLIPS string literal for `text` ("..." with quotes and backslashes escaped).
    static std::string quote(const std::string& text);

    // Called by the error router with what CLIPS prints on werror and wwarning.
    void capture(const char* text) { errors_ += text; }

private:
    std::string take_errors();
    void* env_;
    std::string errors_;
};

}  // namespace asmplan
