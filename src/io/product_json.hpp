// SPDX-License-Identifier: Apache-2.0
// The product file format (docs/product-format.md): reading with field-level errors, writing.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "model/product.hpp"
#include "util/file.hpp"

namespace asmplan {

inline constexpr int product_format_version = 1;

// Parses and validates. `source` names the file in messages; `base_dir` resolves a precedence
// matrix given as a CSV file name (or a relation-matrix table file), which must lie inside
// `base_dir`: an absolute path, a "../" or a symbolic link out of it is refused, so a product
// file can make asmplan read nothing outside its own folder. Throws ParseError /
// ValidationError / IoError.
Product parse_product(const std::string& text, const std::string& source,
                      const std::string& base_dir = ".");
Product read_product_file(const std::string& path);

// The file `name` inside `base_dir`, or a ValidationError naming `field` (see parse_product).
std::string confined_path(const std::string& base_dir, const std::string& name, const std::string& source, const std::string& field);

// product_to_json writes a matrix as rows up to this many parts (what a person types and reads).
// Beyond, a matrix with fewer than a third of its cells non-zero is written as those cells,
// {"entries": [[i, j, value], ...]} (a 2,000-part product's nine dense 0/1 matrices would be 36
// million cells), and a denser one (travel costs) as rows, one number per cell.
inline constexpr int dense_matrix_parts = 64;
nlohmann::json product_to_json(const Product& product);
nlohmann::json attributes_to_json(const PartAttributes& attributes);
/// The file's text; a ValidationError when it would exceed `limit`, the most any reader takes
/// (util/file.hpp): asmplan never writes a product it cannot read back.
std::string product_file_text(const Product& product, std::uintmax_t limit = max_input_bytes);
void write_product_file(const std::string& path, const Product& product);

// The "shell" section of an enclosed-shell product (docs/shell-products.md); the database
// stores it as this JSON. Throws ValidationError naming `source` and the field.
ShellModel shell_from_json(const nlohmann::json& doc, const std::string& source, int part_count);
nlohmann::json shell_to_json(const ShellModel& shell);

// Parses JSON text; a syntax error becomes ParseError "SOURCE:LINE:COLUMN: ...".
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

}  // namespace asmplan
