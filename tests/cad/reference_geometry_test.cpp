// SPDX-License-Identifier: Apache-2.0
// Issue 29, item 1: what real CAD files carry beside a part's solid. An assembly written here
// with OpenCASCADE: a plate whose shape also holds a datum plane across the whole assembly and a
// datum axis, a block given as a closed shell, a block given as six loose faces, and a leaf that
// is a datum axis alone. The datum plane must not block the blocks; the shells become solids;
// the axis alone is no part; each is counted.
#include <gtest/gtest.h>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRep_Builder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Pln.hxx>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "cad/cad_import.hpp"
#include "cad/part_solids.hpp"
#include "planning/cad_import.hpp"
#include "../support/cli_run.hpp"
#include "../support/step_builder.hpp"

namespace asmplan {
namespace {

using testing::box;
using testing::ScratchDir;

TopoDS_Shape compound_of(const std::vector<TopoDS_Shape>& shapes) {
    BRep_Builder builder;
    TopoDS_Compound c;
    builder.MakeCompound(c);
    for (const TopoDS_Shape& s : shapes) builder.Add(c, s);
    return c;
}

TopoDS_Shape axis_edge(double x, double y, double z0, double z1) {
    return BRepBuilderAPI_MakeEdge(gp_Pnt(x, y, z0), gp_Pnt(x, y, z1)).Shape();
}

// The solid's closed shell, without the solid.
TopoDS_Shape shell_of(const TopoDS_Shape& solid) {
    TopExp_Explorer e(solid, TopAbs_SHELL);
    return e.Current();
}

// The solid's faces, each on its own: a "surface body".
TopoDS_Shape loose_faces_of(const TopoDS_Shape& solid) {
    std::vector<TopoDS_Shape> faces;
    for (TopExp_Explorer e(solid, TopAbs_FACE); e.More(); e.Next()) faces.push_back(e.Current());
    return compound_of(faces);
}

std::set<int> blockers(const CadImport& c, int k, Direction d) {
    std::set<int> out;
    const auto& row = c.removal.at(d)[static_cast<std::size_t>(k)];
    for (std::size_t j = 0; j < row.size(); ++j)
        if (row[j]) out.insert(static_cast<int>(j));
    return out;
}

TEST(ReferenceGeometry, PartSolidsKeepsVolumesAndCountsTheRest) {
    const TopoDS_Shape datum_plane =
        BRepBuilderAPI_MakeFace(gp_Pln(gp_Pnt(0, 0, 50), gp_Dir(0, 0, 1)), -10, 110, -10, 110).Shape();
    const PartSolids plate =
        part_solids(compound_of({box(0, 0, 0, 100, 100, 10), datum_plane, axis_edge(50, 50, -20, 80)}), 0.01);
    EXPECT_EQ(plate.count, 1);
    EXPECT_EQ(plate.skipped.open_faces, 1);
    EXPECT_EQ(plate.skipped.free_curves, 1);
    EXPECT_EQ(plate.skipped.sewn_solids, 0);
    const PartSolids shell = part_solids(shell_of(box(0, 0, 10, 20, 20, 30)), 0.01);
    EXPECT_EQ(shell.count, 1);
    EXPECT_EQ(shell.skipped.sewn_solids, 1);
    EXPECT_EQ(shell.skipped.open_faces, 0);
    const PartSolids loose = part_solids(loose_faces_of(box(30, 0, 10, 50, 20, 30)), 0.01);
    EXPECT_EQ(loose.count, 1);
    EXPECT_EQ(loose.skipped.sewn_solids, 1);
    // Five faces of a box close nothing: all five are open faces, and there is no solid.
    std::vector<TopoDS_Shape> five;
    for (TopExp_Explorer e(box(0, 0, 0, 1, 1, 1), TopAbs_FACE); e.More() && five.size() < 5; e.Next())
        five.push_back(e.Current());
    const PartSolids open = part_solids(compound_of(five), 0.01);
    EXPECT_EQ(open.count, 0);
    EXPECT_EQ(open.skipped.open_faces, 5);
    const PartSolids axis = part_solids(axis_edge(0, 0, 0, 10), 0.01);
    EXPECT_EQ(axis.count, 0);
    EXPECT_EQ(axis.skipped.free_curves, 1);
}

TEST(ReferenceGeometry, AnAssemblyWithDatumsShellsAndLooseFacesImportsAndPlans) {
    ScratchDir dir;
    const std::string path = dir.path("datums.step");
    const TopoDS_Shape datum_plane =
        BRepBuilderAPI_MakeFace(gp_Pln(gp_Pnt(0, 0, 50), gp_Dir(0, 0, 1)), -10, 110, -10, 110).Shape();
    ASSERT_TRUE(testing::write_step_assembly(
        path, "datums",
        {{"plate", compound_of({box(0, 0, 0, 100, 100, 10), datum_plane, axis_edge(50, 50, -20, 80)})},
         {"shell_block", shell_of(box(0, 0, 10, 20, 20, 30))},
         {"loose_block", loose_faces_of(box(30, 0, 10, 50, 20, 30))},
         {"datum_axis", axis_edge(80, 80, 0, 60)}}));
    const CadImport c = import_cad(path);
    ASSERT_EQ(c.assembly.parts.size(), 3u);
    std::map<std::string, int> index;
    for (std::size_t k = 0; k < c.assembly.parts.size(); ++k) index[c.assembly.parts[k].name] = static_cast<int>(k);
    ASSERT_EQ(index.count("plate") + index.count("shell_block") + index.count("loose_block"), 3u);
    EXPECT_NEAR(c.assembly.parts[static_cast<std::size_t>(index["plate"])].volume, 100 * 100 * 10, 1e-6);
    EXPECT_NEAR(c.assembly.parts[static_cast<std::size_t>(index["shell_block"])].volume, 20 * 20 * 20, 1e-6);
    EXPECT_NEAR(c.assembly.parts[static_cast<std::size_t>(index["loose_block"])].volume, 20 * 20 * 20, 1e-6);
    const SkippedGeometry& s = c.assembly.skipped;
    EXPECT_EQ(s.open_faces, 1);
    EXPECT_EQ(s.free_curves, 2);  // the plate's axis and the axis leaf
    EXPECT_EQ(s.reference_leaves, 1);
    EXPECT_EQ(s.sewn_solids, 2);
    // The blocks sit on the plate: it holds them from below only. Were the datum plane at
    // z = 50 part of the plate, it would block both upwards.
    for (const char* block : {"shell_block", "loose_block"}) {
        EXPECT_EQ(blockers(c, index[block], Direction::MinusZ), (std::set<int>{index["plate"]})) << block;
        EXPECT_TRUE(blockers(c, index[block], Direction::PlusZ).empty()) << block;
    }
    // The summary says what was skipped, and the product checks.
    const testing::CliResult imported = testing::run({"import-cad", path, "--out", dir.path("datums.json")});
    EXPECT_EQ(imported.code, 0) << imported.err;
    EXPECT_NE(imported.out.find("skipped as reference geometry: 1 open faces, 2 free curves, 0 free points, 0 solids of no "
                                "volume, 1 leaves with no face, 0 bodies of surfaces beside a solid"),
              std::string::npos)
        << imported.out;
    EXPECT_NE(imported.out.find("made solid from closed shells or sewn faces: 2"), std::string::npos) << imported.out;
    EXPECT_EQ(testing::run({"check", dir.path("datums.json")}).code, 0);
}

TEST(ReferenceGeometry, APartWithFacesThatCloseNoVolumeIsRefusedByName) {
    ScratchDir dir;
    const std::string path = dir.path("open.step");
    std::vector<TopoDS_Shape> five;
    for (TopExp_Explorer e(box(0, 0, 20, 10, 10, 30), TopAbs_FACE); e.More() && five.size() < 5; e.Next())
        five.push_back(e.Current());
    ASSERT_TRUE(
        testing::write_step_assembly(path, "open", {{"base", box(0, 0, 0, 50, 50, 10)}, {"open_box", compound_of(five)}}));
    try {
        import_cad(path);
        FAIL() << "a part of five faces was accepted";
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("part 'open/open_box' has no volume: 5 faces that close no solid"),
                  std::string::npos)
            << e.what();
    }
}

// The two AS1 files refused before ("has no solid"): Creo's AP203, whose leaves carry datum axes
// beside each solid and five leaves of datums alone, and I-DEAS's AP214, with wireframe siblings.
// Each is the 18-part AS1 (as the OpenCASCADE file, CadImportAs1.*), its datums are counted as
// skipped, and a feasible sequence exists. Under the sanitizers (ten times slower) the I-DEAS
// file alone, the quicker: the Creo one takes a minute there.
TEST(ReferenceGeometry, TheCreoAndIdeasAs1FilesImportWithTheirDatumsSkipped) {
    std::vector<std::string> files{"occt_trj7_as1-id-214.stp"};
    if (std::getenv("ASMPLAN_SANITIZER_SUBSET") == nullptr) files.emplace_back("as1_pe_203.stp");
    for (const std::string& name : files) {
        const std::string path = std::string(ASMPLAN_SHARED_DIR) + "/cad/real/" + name;
        if (!std::filesystem::is_regular_file(path)) GTEST_SKIP() << path << " is absent (the shared folder beside the clone)";
        ScratchDir dir;
        const testing::CliResult imported = testing::run({"import-cad", path, "--out", dir.path("as1.json"), "--json"});
        ASSERT_EQ(imported.code, 0) << imported.err;
        const nlohmann::json summary = nlohmann::json::parse(imported.out);
        EXPECT_EQ(summary["parts"], 18) << name;
        EXPECT_GT(summary["skipped"]["free_curves"].get<int>(), 0) << name;
        EXPECT_GT(summary["skipped"]["reference_leaves"].get<int>(), 0) << name;
        const testing::CliResult checked = testing::run({"check", dir.path("as1.json")});
        EXPECT_EQ(checked.code, 0) << checked.out << checked.err;
        EXPECT_NE(checked.out.find("a feasible sequence exists"), std::string::npos) << checked.out;
    }
}

// The Fusion 360 arm (115 parts, as the issue counts them): each screw's cosmetic thread is a
// body of surfaces beside its solid, skipped; one conical face BRepMesh leaves bare at the
// import's deflection is meshed in a coarser pass, and counted. Before: refused for the first.
TEST(ReferenceGeometry, TheFusionArmImportsWithItsThreadSurfacesSkippedAndItsBareConeMeshedCoarser) {
    if (std::getenv("ASMPLAN_SANITIZER_SUBSET") != nullptr) GTEST_SKIP() << "a 115-part file: a minute under the sanitizers";
    const std::string path = std::string(ASMPLAN_SHARED_DIR) + "/cad/real/lcr_arm.step";
    if (!std::filesystem::is_regular_file(path)) GTEST_SKIP() << path << " is absent (the shared folder beside the clone)";
    const CadImport c = import_cad(path);
    EXPECT_EQ(c.assembly.parts.size(), 115u);
    EXPECT_GT(c.assembly.skipped.surface_leaves, 0);
    EXPECT_GE(c.assembly.skipped.coarse_faces, 1);
    for (const CadPart& p : c.assembly.parts) EXPECT_FALSE(p.mesh.triangles.empty()) << p.name;
}

}  // namespace
}  // namespace asmplan
