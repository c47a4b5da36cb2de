// SPDX-License-Identifier: Apache-2.0
#include "io/references_json.hpp"

#include <fmt/format.h>

#include "util/file.hpp"
#include "util/json_fields.hpp"
#include "io/product_json.hpp"
#include "util/errors.hpp"
#include "util/data_paths.hpp"

namespace asmplan {

std::vector<Reference> read_references(const std::string& path) {
    const nlohmann::json doc = parse_json_text(read_text_file(path), path);
    auto fail = [&](const std::string& field, const std::string& message) {
        throw ValidationError(fmt::format("{}: {}: {}", path, field, message));
    };
    if (!doc.is_object() || !doc.contains("references") || !doc["references"].is_array())
        fail("references", "required array is missing");
    std::vector<Reference> out;
    const auto& list = doc["references"];
    for (std::size_t k = 0; k < list.size(); ++k) {
        const std::string at = fmt::format("references[{}]", k);
        if (!list[k].is_object()) fail(at, "expected an object");
        Reference r;
        std::string* fields[] = {&r.key, &r.authors, &r.title, &r.venue, &r.year, &r.note};
        const char* names[] = {"key", "authors", "title", "venue", "year", "note"};
        for (std::size_t f = 0; f < 6; ++f) {
            if (!list[k].contains(names[f])) {
                if (std::string(names[f]) == "note") continue;
                fail(at + "." + names[f], "required string is missing");
            }
            *fields[f] = string_field(list[k][names[f]], path, at + "." + names[f], 1000);
        }
        out.push_back(std::move(r));
    }
    return out;
}

std::vector<Reference> bundled_references() { return read_references(default_data_dir() + "/references/papers.json"); }

std::string format_reference(const Reference& r) { return fmt::format("{}. {}. {}, {}.", r.authors, r.title, r.venue, r.year); }

std::vector<Reference> cited_in(const std::string& text, const std::vector<Reference>& references) {
    std::vector<Reference> out;
    for (const auto& r : references)
        if (text.find(r.key) != std::string::npos) out.push_back(r);
    return out;
}

}  // namespace asmplan
