// SPDX-License-Identifier: Apache-2.0
// Whole-file reads and atomic writes, guarded against what careless or hostile paths do.
//
// Reads take regular files only (no FIFO, device or directory), up to max_input_bytes.
// Writes go to an unnamed temporary file in the target's folder (O_TMPFILE where the file
// system has it, so even kill -9 leaves nothing), are linked under a temporary name and renamed
// over the target in one step, so no reader ever sees a half-written file; a target that is a
// symlink, FIFO, device or directory is refused, and so is any file the running command has read
// (an InputScope records them), so no output path replaces an input. Temporary files are
// removed on failure and on SIGINT/SIGTERM.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace asmplan {

inline constexpr std::uintmax_t max_input_bytes = std::uintmax_t{256} << 20;

std::string read_text_file(const std::string& path);
void write_text_file_atomic(const std::string& path, const std::string& content);
/// Creates `path` with `content` unless it exists (then false, and the file is left as it is):
/// the first writer wins, whole, and no one replaces it. With O_TMPFILE nothing but the file is
/// ever left, even by kill -9; without it (NFS), a named temporary file may be.
bool create_file_atomic(const std::string& path, const std::string& content);

/// Writes a set of files as one: into a temporary folder beside `dir`, renamed to `dir` when
/// every file is written (the previous `dir`, if any, is replaced whole). Returns the paths.
struct NamedText {
    std::string name;
    std::string content;
};
std::vector<std::string> write_file_set_atomic(const std::string& dir, const std::vector<NamedText>& files);

/// While one is alive (on this thread), every file read through read_text_file or opened as a
/// database is recorded, and writing over any of them is an error. run_cli holds one per command.
class InputScope {
public:
    InputScope();
    ~InputScope();
    InputScope(const InputScope&) = delete;
    InputScope& operator=(const InputScope&) = delete;
};

/// Records `path` as an input of the running command (a no-op outside an InputScope).
void note_input(const std::string& path);

/// Throws IoError when `path` may not be written: an input of this command, or not a regular file.
void check_output_path(const std::string& path);

}  // namespace asmplan
