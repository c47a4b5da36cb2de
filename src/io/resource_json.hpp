// SPDX-License-Identifier: Apache-2.0
// The resource catalogue file (docs/resources.md): grippers and tools with their attributes.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "model/resource.hpp"

namespace asmplan {

ResourceCatalogue parse_catalogue(const std::string& text, const std::string& source);
ResourceCatalogue read_catalogue_file(const std::string& path);
nlohmann::json catalogue_to_json(const ResourceCatalogue& catalogue);
nlohmann::json resource_to_json(const Resource& r);

}  // namespace asmplan
