// SPDX-License-Identifier: Apache-2.0
#include "util/data_paths.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "util/program.hpp"

namespace asmplan {

namespace {

namespace fs = std::filesystem;

// share/asmplan/<leaf> in the prefix that holds the running module: bin/.. for the program,
// lib/python3/dist-packages/../../.. for the Python module. Only these fixed depths are
// tried, so a build-tree binary never picks up a tree installed elsewhere on the system.
std::string installed_dir(const char* leaf, const char* marker) {
    const std::string module = running_module_path();
    if (module.empty()) return {};
    std::error_code ec;
    fs::path dir = fs::weakly_canonical(fs::path(module), ec).parent_path();
    if (ec) return {};
    for (int depth = 0; depth < 4 && !dir.empty(); ++depth) {
        dir = dir.parent_path();
        const fs::path candidate = dir / "share" / "asmplan" / leaf;
        if (fs::exists(candidate / marker, ec)) return candidate.string();
        if (dir == dir.root_path()) break;
    }
    return {};
}

std::string& share_dir_override() {
    static std::string dir;
    return dir;
}

std::string located(const char* env_name, const char* leaf, const char* marker, const char* source_dir) {
    if (const char* env = std::getenv(env_name); env && *env) return env;
    if (!share_dir_override().empty()) return (fs::path(share_dir_override()) / leaf).string();
    if (std::string installed = installed_dir(leaf, marker); !installed.empty()) return installed;
    return source_dir;
}

}  // namespace

void set_share_dir(const std::string& share_dir) { share_dir_override() = share_dir; }

std::string running_module_path() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&running_module_path), &info) && info.dli_fname && *info.dli_fname) {
        std::error_code ec;
        const fs::path path(info.dli_fname);
        // For the main program dladdr may give the name it was started by; /proc/self/exe is exact.
        if (path.is_absolute() && fs::exists(path, ec)) return path.string();
    }
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) return self.string();
    // Without /proc (a chroot, a minimal container) a program started by its bare name is the
    // first of that name on PATH, as the shell found it.
    if (info.dli_fname && *info.dli_fname && std::string(info.dli_fname).find('/') == std::string::npos) {
        const auto found = find_program(info.dli_fname);
        if (found && fs::path(*found).is_absolute()) return *found;
    }
    return {};
}

std::string default_rules_dir() {
    return located("ASMPLAN_RULES_DIR", "rules", "resource-selection.clp", ASMPLAN_SOURCE_RULES_DIR);
}

std::string default_data_dir() {
    return located("ASMPLAN_DATA_DIR", "data", "resources/catalogue.json", ASMPLAN_SOURCE_DATA_DIR);
}

}  // namespace asmplan
