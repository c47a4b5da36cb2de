// Errors for bad input. The CLI's main() is the one place that maps them to exit codes.
#pragma once

#include <stdexcept>
#include <string>

namespace asmplan {

// Base of every error caused by the user's input: a file, a field, a value.
// The message already names the file, the field and what is wrong.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The file could not be parsed at all (malformed JSON, CSV with non-numbers).
class ParseError : public InputError {
public:
    using InputError::InputError;
};

// The file parsed but its content breaks a rule of the model.
class ValidationError : public InputError {
public:
    using InputError::InputError;
};

// The file could not be read or written.
class IoError : public InputError {
public:
    using InputError::InputError;
};

// A command-line option or solver parameter is wrong.
class UsageError : public InputError {
public:
    using InputError::InputError;
};

}  // namespace asmplan
