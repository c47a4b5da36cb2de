#include "io/file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/errors.hpp"

namespace asmplan {

std::string read_text_file(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw IoError(fmt::format("{}: is a directory, not a file", path));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(fmt::format("{}: cannot open for reading: {}", path, std::strerror(errno)));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw IoError(fmt::format("{}: read failed", path));
    return buffer.str();
}

void write_text_file_atomic(const std::string& path, const std::string& content) {
    const std::string temp = fmt::format("{}.tmp.{}", path, ::getpid());
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out)
            throw IoError(fmt::format("{}: cannot open for writing: {}", path, std::strerror(errno)));
        out << content;
        out.flush();
        if (!out) {
            std::remove(temp.c_str());
            throw IoError(fmt::format("{}: write failed", path));
        }
    }
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        std::remove(temp.c_str());
        throw IoError(fmt::format("{}: cannot replace file: {}", path, ec.message()));
    }
}

}  // namespace asmplan
