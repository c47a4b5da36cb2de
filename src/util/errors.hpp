// SPDX-License-Identifier: Apache-2.0
// Errors for bad input. The CLI's main() is the one place that maps them to exit codes.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace asmplan {

/// Base of every error caused by the user's input: a file, a field, a value.
/// The message already names the file, the field and what is wrong.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The file could not be parsed at all (malformed JSON, CSV with non-numbers).
class ParseError : public InputError {
public:
    using InputError::InputError;
};

/// The file parsed but its content breaks a rule of the model.
class ValidationError : public InputError {
public:
    using InputError::InputError;
};

/// The file could not be read or written.
class IoError : public InputError {
public:
    using InputError::InputError;
};

/// A command-line option or solver parameter is wrong.
class UsageError : public InputError {
public:
    using InputError::InputError;
};

/// A message that names fields of a request (planning/): the library says "time_limit", the
/// command line "--time-limit", Python the keyword argument, the server the JSON field. Each
/// face renders the message with its own spelling; what() uses the request's.
struct FieldName {
    std::string name;
};

class FieldMessage {
public:
    using Piece = std::variant<std::string, FieldName>;
    FieldMessage() = default;
    explicit FieldMessage(std::vector<Piece> pieces) : pieces_(std::move(pieces)) {}
    bool empty() const { return pieces_.empty(); }
    std::string render(const std::function<std::string(const std::string&)>& spell) const {
        std::string out;
        for (const Piece& piece : pieces_) {
            if (const auto* text = std::get_if<std::string>(&piece)) out += *text;
            else out += spell(std::get<FieldName>(piece).name);
        }
        return out;
    }
    std::string render() const {
        return render([](const std::string& name) { return name; });
    }

private:
    std::vector<Piece> pieces_;
};

/// A field of a request is wrong or missing.
class RequestError : public UsageError {
public:
    explicit RequestError(FieldMessage message) : UsageError(message.render()), message_(std::move(message)) {}
    RequestError(const std::string& field, const std::string& detail) : RequestError(FieldMessage({FieldName{field}, ": " + detail})) {}
    const FieldMessage& message() const { return message_; }

private:
    FieldMessage message_;
};

/// No plan can be made (exit code 1): a part that no resource fits, no feasible sequence.
struct NoPlan : std::runtime_error {
    using std::runtime_error::runtime_error;
    /// A message naming request fields, which each face spells its own way.
    explicit NoPlan(FieldMessage m) : std::runtime_error(m.render()), message(std::move(m)) {}
    FieldMessage message;
};

/// A well-formed product that says it cannot be assembled (a precedence cycle): "no feasible
/// plan", found while reading it.
struct InfeasibleProduct : NoPlan {
    using NoPlan::NoPlan;
};

}  // namespace asmplan
