// SPDX-License-Identifier: Apache-2.0
#include "kbs/clips_engine.hpp"

extern "C" {
#include <clips/clips.h>
}

#include <fmt/format.h>

#include <mutex>
#include <regex>

#include "util/file.hpp"

namespace asmplan {

namespace {

// CLIPS prints errors through routers; one router per environment hands them to its engine
// (the router's context).
int query(void*, const char* name) {
    const std::string n = name;
    return n == "werror" || n == "wwarning";
}

int print(void* env, const char*, const char* text) {
    static_cast<ClipsEngine*>(GetEnvironmentRouterContext(env))->capture(text);
    return 1;
}

std::string tidy(std::string text) {
    // Collapse CLIPS's multi-line report into one line.
    for (char& c : text)
        if (c == '\n' || c == '\t') c = ' ';
    text = std::regex_replace(text, std::regex(" +"), " ");
    while (!text.empty() && text.front() == ' ') text.erase(text.begin());
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

}  // namespace

ClipsEngine::ClipsEngine() : env_(CreateEnvironment()) {
    if (!env_) throw RuleError("cannot create a CLIPS environment");
    EnvAddRouterWithContext(env_, "asmplan-capture", 40, query, print, nullptr, nullptr, nullptr, this);
}

ClipsEngine::~ClipsEngine() { DestroyEnvironment(env_); }

std::string ClipsEngine::take_errors() {
    std::string out = tidy(errors_);
    errors_.clear();
    return out;
}

std::string ClipsEngine::quote(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

void ClipsEngine::load_file(const std::string& path) { load_text(read_text_file(path), path); }

void ClipsEngine::load_text(const std::string& text, const std::string& source) {
    // Split the file into top-level constructs, tracking lines, strings and comments, so that
    // each construct is built alone and an error points at its line.
    int depth = 0, line = 1, start_line = 0;
    std::size_t start = 0;
    bool in_string = false;
    for (std::size_t k = 0; k < text.size(); ++k) {
        const char c = text[k];
        if (c == '\n') ++line;
        if (in_string) {
            if (c == '\\') {
                if (k + 1 < text.size() && text[k + 1] == '\n') ++line;
                ++k;
            } else if (c == '"') {
                in_string = false;
            }
            continue;
        }
        if (c == ';') {
            while (k + 1 < text.size() && text[k + 1] != '\n') ++k;
            continue;
        }
        if (c == '"') {
            if (depth == 0) throw RuleError(fmt::format("{}:{}: a string outside any construct", source, line));
            in_string = true;
        } else if (c == '(') {
            if (depth == 0) {
                start = k;
                start_line = line;
            }
            ++depth;
        } else if (c == ')') {
            if (depth == 0) throw RuleError(fmt::format("{}:{}: unbalanced ')'", source, line));
            if (--depth == 0) {
                const std::string construct = text.substr(start, k - start + 1);
                if (!EnvBuild(env_, construct.c_str())) {
                    const std::string head = construct.substr(0, construct.find('\n'));
                    const std::string errors = take_errors();
                    throw RuleError(fmt::format("{}:{}: CLIPS refused {}: {}", source, start_line, head,
                                                errors.empty() ? "syntax error" : errors));
                }
                take_errors();  // warnings are not errors
            }
        } else if (depth == 0 && !std::isspace(static_cast<unsigned char>(c))) {
            throw RuleError(fmt::format("{}:{}: unexpected '{}' outside any construct", source, line, c));
        }
    }
    if (in_string) throw RuleError(fmt::format("{}:{}: unterminated string", source, start_line));
    if (depth != 0) throw RuleError(fmt::format("{}:{}: '(' opened here is never closed", source, start_line));
}

void ClipsEngine::reset() { EnvReset(env_); }

void ClipsEngine::assert_fact(const std::string& fact) {
    if (!EnvAssertString(env_, fact.c_str())) {
        const std::string errors = take_errors();
        throw RuleError(fmt::format("CLIPS refused the fact {}: {}", fact, errors.empty() ? "invalid fact" : errors));
    }
}

long long ClipsEngine::run(long long limit) {
    const long long fired = EnvRun(env_, limit);
    const std::string errors = take_errors();
    if (!errors.empty() && errors.find("ERROR") != std::string::npos) throw RuleError("CLIPS run failed: " + errors);
    return fired;
}

namespace {

ClipsValue convert(void* env, int type, void* value) {
    ClipsValue v;
    switch (type) {
        case SYMBOL:
            v.kind = ClipsValue::Kind::Symbol;
            v.text = ValueToString(value);
            break;
        case STRING:
            v.kind = ClipsValue::Kind::String;
            v.text = ValueToString(value);
            break;
        case INTEGER:
            v.kind = ClipsValue::Kind::Integer;
            v.number = static_cast<double>(ValueToLong(value));
            break;
        case FLOAT:
            v.kind = ClipsValue::Kind::Float;
            v.number = ValueToDouble(value);
            break;
        case MULTIFIELD: {
            v.kind = ClipsValue::Kind::Multifield;
            const long n = GetMFLength(value);
            for (long k = 1; k <= n; ++k) v.items.push_back(convert(env, GetMFType(value, k), GetMFValue(value, k)));
            break;
        }
        default:
            break;
    }
    return v;
}

}  // namespace

std::vector<ClipsFact> ClipsEngine::facts(const std::string& deftemplate, const std::vector<std::string>& slots) {
    std::vector<ClipsFact> out;
    void* tmpl = EnvFindDeftemplate(env_, deftemplate.c_str());
    if (!tmpl) throw RuleError(fmt::format("the rules define no template '{}'", deftemplate));
    for (void* f = EnvGetNextFactInTemplate(env_, tmpl, nullptr); f; f = EnvGetNextFactInTemplate(env_, tmpl, f)) {
        ClipsFact fact;
        for (const auto& slot : slots) {
            DATA_OBJECT value;
            if (!EnvGetFactSlot(env_, f, slot.c_str(), &value))
                throw RuleError(fmt::format("template '{}' has no slot '{}'", deftemplate, slot));
            fact[slot] = convert(env_, GetType(value), GetValue(value));
        }
        out.push_back(std::move(fact));
    }
    return out;
}

std::vector<std::string> ClipsEngine::allowed_symbols(const std::string& deftemplate, const std::string& slot) {
    void* tmpl = EnvFindDeftemplate(env_, deftemplate.c_str());
    if (!tmpl) throw RuleError(fmt::format("the rules define no template '{}'", deftemplate));
    DATA_OBJECT value;
    EnvDeftemplateSlotAllowedValues(env_, tmpl, slot.c_str(), &value);
    std::vector<std::string> out;
    const ClipsValue v = convert(env_, GetType(value), GetValue(value));
    for (const ClipsValue& item : v.items)
        if (item.kind == ClipsValue::Kind::Symbol) out.push_back(item.text);
    return out;
}

}  // namespace asmplan
