// SPDX-License-Identifier: Apache-2.0
#include "util/file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <set>
#include <utility>

#include "util/errors.hpp"

namespace asmplan {

namespace fs = std::filesystem;

namespace {

// ---- inputs of the running command ---------------------------------------------------------

using FileId = std::pair<dev_t, ino_t>;

thread_local std::set<FileId>* inputs = nullptr;

bool file_id(const std::string& path, FileId& id) {
    struct stat st{};
    if (::stat(path.c_str(), &st) != 0) return false;
    id = {st.st_dev, st.st_ino};
    return true;
}

// ---- temporary files, removed on SIGINT and SIGTERM ----------------------------------------

// A fixed table, so the signal handler needs no allocation: each slot holds a path while its
// flag is set.
constexpr std::size_t temp_slots = 64;
std::array<std::array<char, 4096>, temp_slots> temp_paths{};
std::array<std::atomic<bool>, temp_slots> temp_used{};
std::once_flag handlers_installed;

extern "C" void remove_temporaries_and_reraise(int signal_number) {
    for (std::size_t k = 0; k < temp_slots; ++k)
        if (temp_used[k].load()) {
            // A set of files is a folder: its files first, then the folder (rmdir fails while
            // it is not empty, unlink fails on a folder; both are harmless).
            ::unlink(temp_paths[k].data());
            ::rmdir(temp_paths[k].data());
        }
    ::signal(signal_number, SIG_DFL);
    ::raise(signal_number);
}

void install_handlers() {
    std::call_once(handlers_installed, [] {
        for (int s : {SIGINT, SIGTERM}) {
            struct sigaction current{};
            ::sigaction(s, nullptr, &current);
            if (current.sa_handler != SIG_DFL) continue;  // the embedding program has its own
            struct sigaction action{};
            action.sa_handler = remove_temporaries_and_reraise;
            sigemptyset(&action.sa_mask);
            ::sigaction(s, &action, nullptr);
        }
    });
}

// Registers a temporary path for removal on a signal; unregisters on destruction.
class TempGuard {
public:
    explicit TempGuard(const std::string& path) {
        install_handlers();
        for (std::size_t k = 0; k < temp_slots && path.size() < temp_paths[k].size(); ++k) {
            bool expected = false;
            if (!temp_used[k].load() && slot_ < 0) {
                std::memcpy(temp_paths[k].data(), path.c_str(), path.size() + 1);
                if (temp_used[k].compare_exchange_strong(expected, true)) slot_ = static_cast<int>(k);
            }
        }
    }
    ~TempGuard() {
        if (slot_ >= 0) temp_used[static_cast<std::size_t>(slot_)] = false;
    }
    TempGuard(const TempGuard&) = delete;
    TempGuard& operator=(const TempGuard&) = delete;

private:
    int slot_ = -1;
};

std::string temp_name(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    return (target.parent_path() / fmt::format(".{}.tmp.{}.{}", target.filename().string(), ::getpid(), counter++)).string();
}

bool write_all(int fd, const std::string& content) {
    std::size_t done = 0;
    while (done < content.size()) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += static_cast<std::size_t>(n);
    }
    return true;
}

}  // namespace

InputScope::InputScope() { inputs = new std::set<FileId>(); }

InputScope::~InputScope() {
    delete inputs;
    inputs = nullptr;
}

void note_input(const std::string& path) {
    FileId id;
    if (inputs && file_id(path, id)) inputs->insert(id);
}

void check_output_path(const std::string& path) {
    struct stat st{};
    if (::lstat(path.c_str(), &st) != 0) return;  // a new file
    if (S_ISLNK(st.st_mode)) throw IoError(fmt::format("{}: is a symbolic link; asmplan writes regular files only", path));
    if (S_ISDIR(st.st_mode)) throw IoError(fmt::format("{}: is a directory, not a file", path));
    if (!S_ISREG(st.st_mode)) throw IoError(fmt::format("{}: is not a regular file (a FIFO, socket or device); refusing to write it", path));
    if (inputs && inputs->count({st.st_dev, st.st_ino}))
        throw IoError(fmt::format("{}: is an input of this command; refusing to write over it", path));
}

std::string read_text_file(const std::string& path) {
    // O_NONBLOCK: opening a FIFO must not wait for a writer before fstat can refuse it.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) throw IoError(fmt::format("{}: cannot open for reading: {}", path, std::strerror(errno)));
    struct stat st{};
    if (::fstat(fd, &st) != 0) {
        ::close(fd);
        throw IoError(fmt::format("{}: cannot read: {}", path, std::strerror(errno)));
    }
    if (S_ISDIR(st.st_mode)) {
        ::close(fd);
        throw IoError(fmt::format("{}: is a directory, not a file", path));
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(fd);
        throw IoError(fmt::format("{}: is not a regular file (a FIFO, socket or device)", path));
    }
    if (static_cast<std::uintmax_t>(st.st_size) > max_input_bytes) {
        ::close(fd);
        throw IoError(fmt::format("{}: is {} bytes; inputs are limited to {} MiB", path, st.st_size, max_input_bytes >> 20));
    }
    std::string text;
    text.resize(static_cast<std::size_t>(st.st_size));
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::read(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int error = errno;
            ::close(fd);
            throw IoError(fmt::format("{}: read failed: {}", path, std::strerror(error)));
        }
        if (n == 0) break;  // the file shrank while being read
        done += static_cast<std::size_t>(n);
    }
    text.resize(done);
    ::close(fd);
    if (inputs) inputs->insert({st.st_dev, st.st_ino});
    return text;
}

namespace {

// Writes `content` under a temporary name beside `path` (unnamed until complete where the file
// system allows) and returns that name; the caller renames it over `path`.
// `content` written and synced into an unnamed file in the folder of `path` (O_TMPFILE), whose
// descriptor is returned; -1 where there is no such file: no /proc to name it through (a chroot,
// a minimal container) or a file system without O_TMPFILE (NFS).
int unnamed_file(const std::string& path, const std::string& content) {
    const fs::path target(path);
    const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    static const bool proc_mounted = ::access("/proc/self/fd", X_OK) == 0;
    const int fd = proc_mounted ? ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644) : -1;
    if (fd < 0) return -1;
    if (!write_all(fd, content) || ::fsync(fd) != 0) {
        const int error = errno ? errno : EIO;
        ::close(fd);
        throw IoError(fmt::format("{}: write failed: {}", path, std::strerror(error)));
    }
    return fd;
}

// Gives the unnamed file `fd` the name `name` (failing on an existing file) and closes it;
// returns 0 or the errno.
int name_unnamed_file(int fd, const std::string& name) {
    const std::string self = fmt::format("/proc/self/fd/{}", fd);
    const int linked = ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW);
    const int error = errno;
    ::close(fd);
    return linked == 0 ? 0 : error;
}

std::string stage_file(const std::string& path, const std::string& content, const std::string& temp) {
    const int unnamed = unnamed_file(path, content);
    if (unnamed >= 0) {
        if (const int error = name_unnamed_file(unnamed, temp); error != 0)
            throw IoError(fmt::format("{}: cannot create the file: {}", path, std::strerror(error)));
        return temp;
    }
    // Without an unnamed file the temporary file has its name from the start.
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) throw IoError(fmt::format("{}: cannot open for writing: {}", path, std::strerror(errno)));
    if (!write_all(fd, content) || ::fsync(fd) != 0) {
        const int error = errno ? errno : EIO;
        ::close(fd);
        ::unlink(temp.c_str());
        throw IoError(fmt::format("{}: write failed: {}", path, std::strerror(error)));
    }
    ::close(fd);
    return temp;
}

std::string temp_beside(const std::string& path) {
    const fs::path target(path);
    return temp_name(target.parent_path().empty() ? fs::path(".") / target : target);
}

}  // namespace

void write_text_file_atomic(const std::string& path, const std::string& content) {
    check_output_path(path);
    const std::string temp = temp_beside(path);
    TempGuard guard(temp);
    stage_file(path, content, temp);
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        const int error = errno;
        ::unlink(temp.c_str());
        throw IoError(fmt::format("{}: cannot replace the file: {}", path, std::strerror(error)));
    }
}

bool create_file_atomic(const std::string& path, const std::string& content) {
    check_output_path(path);
    if (const int fd = unnamed_file(path, content); fd >= 0) {
        // The unnamed file gets its one name or none: kill -9 at any moment leaves nothing else.
        const int error = name_unnamed_file(fd, path);
        if (error == 0) return true;
        if (error == EEXIST) return false;
        throw IoError(fmt::format("{}: cannot create the file: {}", path, std::strerror(error)));
    }
    // Without O_TMPFILE (NFS, a file system or kernel without it): a named temporary file, then a
    // hard link, which fails on an existing target as rename would not.
    const std::string temp = temp_beside(path);
    TempGuard guard(temp);
    stage_file(path, content, temp);
    const int linked = ::link(temp.c_str(), path.c_str());
    const int error = errno;
    ::unlink(temp.c_str());
    if (linked == 0) return true;
    if (error == EEXIST) return false;
    throw IoError(fmt::format("{}: cannot create the file: {}", path, std::strerror(error)));
}

std::vector<std::string> write_file_set_atomic(const std::string& dir, const std::vector<NamedText>& files) {
    const fs::path target = fs::path(dir).lexically_normal();
    const fs::path clean = target.filename().empty() ? target.parent_path() : target;
    struct stat st{};
    const bool exists = ::lstat(clean.c_str(), &st) == 0;
    if (exists && !S_ISDIR(st.st_mode)) throw IoError(fmt::format("{}: exists and is not a directory", dir));
    std::set<std::string> names;
    for (const auto& f : files) {
        if (f.name.empty() || f.name.find('/') != std::string::npos || f.name == "." || f.name == "..")
            throw IoError(fmt::format("{}: '{}' is not a file name", dir, f.name));
        if (!names.insert(f.name).second) throw IoError(fmt::format("{}: two files of the set are named '{}'", dir, f.name));
    }
    std::error_code ec;
    if (!clean.parent_path().empty()) fs::create_directories(clean.parent_path(), ec);
    if (ec) throw IoError(fmt::format("{}: cannot create the directory: {}", clean.parent_path().string(), ec.message()));
    if (exists) {
        // Into an existing folder: every file is staged first, and only when all are written are
        // they renamed into place, so a failure leaves the folder as it was. Other files of the
        // folder stay.
        for (const auto& f : files) check_output_path((clean / f.name).string());
        std::vector<std::string> staged, written;
        std::vector<std::unique_ptr<TempGuard>> guards;
        try {
            for (const auto& f : files) {
                const std::string path = (clean / f.name).string();
                staged.push_back(temp_beside(path));
                guards.push_back(std::make_unique<TempGuard>(staged.back()));
                stage_file(path, f.content, staged.back());
            }
        } catch (...) {
            for (const auto& t : staged) ::unlink(t.c_str());
            throw;
        }
        for (std::size_t k = 0; k < files.size(); ++k) {
            written.push_back((clean / files[k].name).string());
            if (::rename(staged[k].c_str(), written.back().c_str()) != 0) {
                const int error = errno;
                for (std::size_t j = k; j < staged.size(); ++j) ::unlink(staged[j].c_str());
                throw IoError(fmt::format("{}: cannot replace the file: {}", written.back(), std::strerror(error)));
            }
        }
        return written;
    }
    const std::string temp = temp_name(clean);
    TempGuard guard(temp);
    if (::mkdir(temp.c_str(), 0755) != 0) throw IoError(fmt::format("{}: cannot create the directory: {}", dir, std::strerror(errno)));
    try {
        for (const auto& f : files) write_text_file_atomic((fs::path(temp) / f.name).string(), f.content);
    } catch (...) {
        fs::remove_all(temp, ec);
        throw;
    }
    if (::rename(temp.c_str(), clean.c_str()) != 0) {
        const int error = errno;
        fs::remove_all(temp, ec);
        throw IoError(fmt::format("{}: cannot create the directory: {}", dir, std::strerror(error)));
    }
    std::vector<std::string> written;
    written.reserve(files.size());
    for (const auto& f : files) written.push_back((clean / f.name).string());
    return written;
}

}  // namespace asmplan
