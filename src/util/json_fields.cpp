// SPDX-License-Identifier: Apache-2.0
#include "util/json_fields.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "util/errors.hpp"

namespace asmplan {

using nlohmann::json;

void field_error(const std::string& source, const std::string& field, const std::string& message) {
    throw ValidationError(fmt::format("{}: {}: {}", source, field, message));
}

std::string excerpt(const std::string& text, std::size_t limit) {
    std::string out;
    for (unsigned char c : text) {
        if (out.size() >= limit) return out + "...";
        // Control bytes are shown escaped so a message never carries a line break or escape.
        if (c < 0x20 || c == 0x7f) out += fmt::format("\\x{:02x}", c);
        else out += static_cast<char>(c);
    }
    return out;
}

std::string excerpt(const json& v, std::size_t limit) {
    if (v.is_structured()) return v.is_array() ? fmt::format("an array of {}", v.size()) : "an object";
    return excerpt(v.dump(-1, ' ', true, json::error_handler_t::replace), limit);
}

std::int64_t integer_field(const json& v, const std::string& source, const std::string& field, std::int64_t low,
                           std::int64_t high) {
    auto range = [&] { return fmt::format("expected an integer in [{}, {}], got {}", low, high, excerpt(v)); };
    if (!v.is_number_integer()) field_error(source, field, range());
    if (v.is_number_unsigned()) {
        const auto u = v.get<std::uint64_t>();
        if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) || static_cast<std::int64_t>(u) > high)
            field_error(source, field, range());
        const auto s = static_cast<std::int64_t>(u);
        if (s < low) field_error(source, field, range());
        return s;
    }
    const auto s = v.get<std::int64_t>();
    if (s < low || s > high) field_error(source, field, range());
    return s;
}

double number_field(const json& v, const std::string& source, const std::string& field, double low, double high) {
    if (!v.is_number()) field_error(source, field, fmt::format("expected a number, got {}", excerpt(v)));
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < low || x > high)
        field_error(source, field, fmt::format("{} is out of range [{:g}, {:g}]", excerpt(v), low, high));
    return x;
}

std::string string_field(const json& v, const std::string& source, const std::string& field, std::size_t max_length) {
    if (!v.is_string()) field_error(source, field, fmt::format("expected a string, got {}", excerpt(v)));
    const std::string& s = v.get_ref<const std::string&>();
    if (s.size() > max_length) field_error(source, field, fmt::format("is {} bytes long; at most {} are allowed", s.size(), max_length));
    return s;
}

int integer_key(const std::string& key, const std::string& source, const std::string& field, int low, int high) {
    const bool decimal = !key.empty() && key.size() <= 9 && key[0] != '0' &&
                         key.find_first_not_of("0123456789") == std::string::npos;
    const long long value = decimal ? std::stoll(key) : 0;
    if (!decimal || value < low || value > high)
        field_error(source, field, fmt::format("'{}' is not an id in [{}, {}]", excerpt(key), low, high));
    return static_cast<int>(value);
}

}  // namespace asmplan
