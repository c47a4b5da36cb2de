// Whole-file reads and atomic writes (temporary file, then rename), so no reader ever sees a
// half-written file.
#pragma once

#include <string>

namespace asmplan {

std::string read_text_file(const std::string& path);
void write_text_file_atomic(const std::string& path, const std::string& content);

}  // namespace asmplan
