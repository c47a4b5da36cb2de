// SPDX-License-Identifier: Apache-2.0
// Issue 29, item 8: a STEP file plans without a cell of its own, in asmplan's generic cell
// (data/workcells/generic.json), its rack slots laid out for the parts, and says so; the
// program passes the controller's checker and every target is solved by the arm's kinematics.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../support/cli_run.hpp"
#include "../support/step_builder.hpp"

namespace asmplan {
namespace {

using testing::box;
using testing::cut;
using testing::cylinder_z;
using testing::fuse;

TEST(GenericCell, AStepFileWithoutACellPlansInTheGenericOneAndSaysSo) {
    testing::ScratchDir dir;
    const std::string path = dir.path("clamp.step");
    ASSERT_TRUE(
        testing::write_step_assembly(path, "clamp",
                                     {{"base", cut(box(0, 0, 0, 120, 80, 15), cylinder_z(60, 40, -1, 16, 4.134 / 2))},
                                      {"jaw", box(10, 10, 15, 40, 70, 45)},
                                      {"screw_M5", fuse(cylinder_z(60, 40, 0, 15, 2.5), cylinder_z(60, 40, 15, 18.5, 4))}}));
    const testing::CliResult plan = testing::run({"plan", path, "--out", dir.path("program"), "--json"});
    ASSERT_EQ(plan.code, 0) << plan.err;
    EXPECT_NE(plan.err.find("planned in asmplan's generic cell"), std::string::npos) << plan.err;
    const nlohmann::json j = nlohmann::json::parse(plan.out);
    int jobs = 0;
    for (const auto& file : j.at("written")) {
        const std::string name = file.get<std::string>();
        if (name.size() < 4 || name.substr(name.size() - 4) != ".JBI") continue;
        ++jobs;
        const testing::CliResult checked = testing::run({"program", "--check", name});
        EXPECT_EQ(checked.code, 0) << name << ": " << checked.out << checked.err;
    }
    EXPECT_GT(jobs, 0);
    // A cell given by the user is used instead, and nothing is said.
    const testing::CliResult own = testing::run({"plan", path, "--out", dir.path("own"), "--workcell",
                                                 std::string(ASMPLAN_DATA_DIR) + "/workcells/bracket_assembly.json"});
    EXPECT_EQ(own.code, 0) << own.err;
    EXPECT_EQ(own.err.find("generic cell"), std::string::npos) << own.err;
}

}  // namespace
}  // namespace asmplan
