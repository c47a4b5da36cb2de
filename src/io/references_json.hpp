// SPDX-License-Identifier: Apache-2.0
// The bibliography: the papers asmplan follows, cited in its docs, help texts, rules and data as
// "Author Year" (data/references/papers.json; docs/references.md prints the same list).
#pragma once

#include <string>
#include <vector>

namespace asmplan {

struct Reference {
    std::string key;  // how the papers are cited: "Song et al. 2014"
    std::string authors, title, venue, year, note;
};

// Throws ValidationError naming the file and the field.
std::vector<Reference> read_references(const std::string& path);
// The bundled list (data/references/papers.json).
std::vector<Reference> bundled_references();

// "Authors. Title. Venue, Year."
std::string format_reference(const Reference& reference);

// The references whose key occurs in `text`, in list order.
std::vector<Reference> cited_in(const std::string& text, const std::vector<Reference>& references);

}  // namespace asmplan
