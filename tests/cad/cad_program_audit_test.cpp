// SPDX-License-Identifier: Apache-2.0
// Issue 30's audit for the STEP assemblies (tests/support/program_audit.hpp): the project's own
// bracket example in its cell, and the CAx-IF AS1 assembly read from the shared folder in
// data/workcells/as1-oc-214.json, their parts as their meshes; each planned with every motion checked, its program clear at
// 1 mm and 0.5°, its targets where forward kinematics puts the tool.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/workcell_json.hpp"
#include "planning/sources.hpp"
#include "../support/binary_dir.hpp"
#include "../support/program_audit.hpp"

namespace asmplan {
namespace {

TEST(CadProgramAudit, TheBracketExampleIsClearInItsCell) {
    std::shared_ptr<const CadAssembly> geometry;
    const Product product = read_product({testing::binary_dir() + "/examples/bracket_assembly.stp", "", ""}, &geometry);
    testing::audit_planned_program(
        product, read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/bracket_assembly.json"), geometry);
}

TEST(CadProgramAudit, TheAs1AssemblyIsClearInItsCell) {
    const std::string as1 = std::string(ASMPLAN_SHARED_DIR) + "/cad/as1-oc-214.stp";
    if (!std::filesystem::exists(as1))
        GTEST_SKIP() << as1 << " is absent: the CAx-IF AS1 assembly is read from the shared folder beside the clone";
    std::shared_ptr<const CadAssembly> geometry;
    const Product product = read_product({as1, "", ""}, &geometry);
    testing::audit_planned_program(product, read_workcell_file(std::string(ASMPLAN_DATA_DIR) + "/workcells/as1-oc-214.json"),
                                   geometry);
}

}  // namespace
}  // namespace asmplan
