// SPDX-License-Identifier: Apache-2.0
// The CAD import of a build without OpenCASCADE (cmake -DASMPLAN_WITH_CAD=OFF): every STEP
// file is refused with the reason, so the command line, Python and the server say the same.
#include <fmt/format.h>

#include "cad/cad_import.hpp"
#include "cad/step_reader.hpp"
#include "util/errors.hpp"

namespace asmplan {

namespace {

[[noreturn]] void refuse(const std::string& path) {
    throw UsageError(
        fmt::format("{}: this asmplan was built without CAD support (cmake -DASMPLAN_WITH_CAD=OFF), so it "
                    "reads no STEP file; build it with OpenCASCADE (libocct-*-dev) to import CAD assemblies",
                    path));
}

}  // namespace

bool cad_support_built() { return false; }

CadAssembly read_step_file(const std::string& path, const StepReadOptions&) { refuse(path); }

CadImport import_cad(const std::string& path, const CadImportOptions&) { refuse(path); }

}  // namespace asmplan
