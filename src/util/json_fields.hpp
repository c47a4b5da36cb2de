// SPDX-License-Identifier: Apache-2.0
// Reading single fields of a JSON document with their type and range checked, so a wrong type
// or an out-of-range number is a ValidationError "SOURCE: FIELD: what is wrong" and never an
// uncaught nlohmann exception or a silently wrapped integer.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace asmplan {

[[noreturn]] void field_error(const std::string& source, const std::string& field, const std::string& message);

/// An integer in [low, high]; a float, a string or a wider integer is an error.
std::int64_t integer_field(const nlohmann::json& v, const std::string& source, const std::string& field, std::int64_t low,
                           std::int64_t high);

/// A finite number in [low, high].
double number_field(const nlohmann::json& v, const std::string& source, const std::string& field, double low, double high);

/// A string of at most max_length bytes.
std::string string_field(const nlohmann::json& v, const std::string& source, const std::string& field,
                         std::size_t max_length = 4096);

/// A key that must be a decimal integer in [low, high], e.g. a part id as an object key: "1abc",
/// "+1", " 1" and "01" are refused.
int integer_key(const std::string& key, const std::string& source, const std::string& field, int low, int high);

/// A value short enough to quote in a message: at most `limit` characters of its JSON text.
std::string excerpt(const nlohmann::json& v, std::size_t limit = 60);
std::string excerpt(const std::string& text, std::size_t limit = 60);

}  // namespace asmplan
