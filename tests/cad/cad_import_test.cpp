// SPDX-License-Identifier: Apache-2.0
// The CAD import against hand-built assemblies with known answers and against AS1 (the CAx-IF
// test assembly, read from ../shared/cad), whose expected facts are read off its drawing: nuts
// under the plate and on the rod's ends, two bolts under the rod.
#include <gtest/gtest.h>

#include <filesystem>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "cad/cad_import.hpp"
#include "cad/sweep_interference.hpp"
#include "constraints/feasibility.hpp"
#include "constraints/frontier.hpp"
#include "constraints/problem.hpp"
#include "io/product_json.hpp"
#include "util/file.hpp"
#include "util/errors.hpp"
#include "../support/cli_run.hpp"
#include "../support/step_builder.hpp"

namespace asmplan {
namespace {

using testing::box;
using testing::cut;
using testing::cylinder_z;
using testing::fuse;
using testing::ScratchDir;

// AS1 is the CAx-IF's public test assembly, not the project's: it is read from the shared folder
// beside the clone (ASMPLAN_SHARED_DIR/cad), and the tests that need it skip where it is absent.
const std::string as1_path = std::string(ASMPLAN_SHARED_DIR) + "/cad/as1-oc-214.stp";

#define REQUIRE_AS1()                                                                                      \
    if (!std::filesystem::is_regular_file(as1_path))                                                        \
    GTEST_SKIP() << as1_path << " is absent: the CAx-IF AS1 assembly is read from the shared folder beside " \
                    "the clone, not shipped with the project"

// The removal directions along which part k leaves the assembled product.
std::set<Direction> free_directions_of(const CadImport& c, int k) {
    std::set<Direction> out;
    for (const auto& [d, m] : c.removal) {
        const auto& row = m[static_cast<std::size_t>(k)];
        if (std::all_of(row.begin(), row.end(), [](int v) { return v == 0; })) out.insert(d);
    }
    return out;
}

std::set<int> blockers(const CadImport& c, int k, Direction d) {
    std::set<int> out;
    const auto& row = c.removal.at(d)[static_cast<std::size_t>(k)];
    for (std::size_t j = 0; j < row.size(); ++j)
        if (row[j]) out.insert(static_cast<int>(j));
    return out;
}

int part_index(const CadImport& c, const std::string& name) {
    for (std::size_t k = 0; k < c.assembly.parts.size(); ++k)
        if (c.assembly.parts[k].name == name) return static_cast<int>(k);
    ADD_FAILURE() << "no part " << name;
    return -1;
}

CadImport import_parts(const ScratchDir& dir, const std::vector<testing::StepPart>& parts, CadImportOptions options = {}) {
    const std::string path = dir.path("assembly.step");
    EXPECT_TRUE(testing::write_step_assembly(path, "assembly", parts));
    return import_cad(path, options);
}

const std::set<Direction> six{all_directions.begin(), all_directions.end()};

TEST(CadImport, PegInABlindHoleLeavesUpwardsOnly) {
    ScratchDir dir;
    // A 40 x 40 x 30 block with a blind hole of radius 5 from its top down to z = 10; the peg
    // fills the hole with the same radius and stands 5 mm proud.
    const auto block = cut(box(0, 0, 0, 40, 40, 30), cylinder_z(20, 20, 10, 31, 5));
    const auto peg = cylinder_z(20, 20, 10, 35, 5);
    const CadImport c = import_parts(dir, {{"block", block}, {"peg", peg}});
    ASSERT_EQ(c.assembly.parts.size(), 2u);
    EXPECT_EQ(free_directions_of(c, 1), (std::set<Direction>{Direction::PlusZ}));
    EXPECT_EQ(free_directions_of(c, 0), (std::set<Direction>{Direction::MinusZ}));
    // The block is the base (largest); the peg goes in downwards, and only so.
    EXPECT_TRUE(c.product.parts[0].base);
    EXPECT_EQ(c.product.parts[1].directions, (std::vector<Direction>{Direction::MinusZ}));
    EXPECT_EQ(c.product.contact[0][1], 1);
}

TEST(CadImport, ALidWithALipLiftsOffAndAPlainLidAlsoSlides) {
    ScratchDir dir;
    const auto tray = cut(box(0, 0, 0, 50, 50, 30), box(5, 5, 5, 45, 45, 31));
    const auto lipped = fuse(box(0, 0, 30, 50, 50, 35), box(5, 5, 27, 45, 45, 30));
    const CadImport with_lip = import_parts(dir, {{"tray", tray}, {"lid", lipped}});
    EXPECT_EQ(free_directions_of(with_lip, 1), (std::set<Direction>{Direction::PlusZ}));
    ScratchDir other;
    const CadImport plain = import_parts(other, {{"tray", tray}, {"lid", box(0, 0, 30, 50, 50, 35)}});
    // Resting on the rim is touching, not colliding: the lid slides off sideways too.
    std::set<Direction> expected = six;
    expected.erase(Direction::MinusZ);
    EXPECT_EQ(free_directions_of(plain, 1), expected);
    EXPECT_EQ(blockers(plain, 1, Direction::MinusZ), (std::set<int>{0}));
}

TEST(CadImport, AStackHeldByAThroughBoltAndNut) {
    ScratchDir dir;
    const auto hole = cylinder_z(30, 30, -20, 40, 5);
    const auto lower = cut(box(0, 0, 0, 60, 60, 10), hole);
    const auto upper = cut(box(0, 0, 10, 60, 60, 20), hole);
    const auto bolt = fuse(cylinder_z(30, 30, -8, 20, 5), cylinder_z(30, 30, 20, 25, 8));
    // A square nut 16 x 16 x 5 under the stack, threaded on the bolt (same diameter).
    const auto nut = cut(box(22, 22, -5, 38, 38, 0), cylinder_z(30, 30, -6, 1, 5));
    const CadImport c = import_parts(dir, {{"lower plate", lower}, {"upper plate", upper}, {"hex bolt", bolt}, {"nut", nut}});
    ASSERT_EQ(c.assembly.parts.size(), 4u);
    EXPECT_EQ(free_directions_of(c, 3), (std::set<Direction>{Direction::MinusZ}));  // the nut
    EXPECT_EQ(free_directions_of(c, 2), (std::set<Direction>{Direction::PlusZ}));   // the bolt
    EXPECT_TRUE(free_directions_of(c, 0).empty());
    EXPECT_TRUE(free_directions_of(c, 1).empty());
    EXPECT_EQ(blockers(c, 1, Direction::PlusZ), (std::set<int>{2}));  // the head holds the upper plate
    EXPECT_EQ(blockers(c, 0, Direction::MinusZ), (std::set<int>{3}));  // the nut holds the lower one
    ASSERT_EQ(c.threaded.size(), 1u);
    EXPECT_EQ(c.threaded[0].nut, 3);
    EXPECT_EQ(c.threaded[0].shaft, 2);
    EXPECT_NEAR(c.threaded[0].diameter, 10.0, 0.05);
    EXPECT_EQ(c.product.precedence[3][2], 1);
    const Part& nut_part = c.product.parts[3];
    EXPECT_EQ(nut_part.type, PartType::Fastener);
    EXPECT_EQ(nut_part.attributes.fastener_type, "nut");
    EXPECT_EQ(nut_part.attributes.head_type, "square");
    EXPECT_NEAR(*nut_part.attributes.head_size_1, 16.0, 0.05);
    EXPECT_EQ(nut_part.attributes.specification, "M10");
    EXPECT_EQ(c.product.parts[2].attributes.fastener_type, "bolt");
    EXPECT_NEAR(*c.product.parts[2].attributes.diameter, 10.0, 0.05);
    // Steel by default: the nut is 16 x 16 x 5 less a 10 mm hole.
    const double nut_volume = 16.0 * 16.0 * 5.0 - M_PI * 25.0 * 5.0;
    EXPECT_NEAR(*nut_part.attributes.mass, nut_volume * 7.85e-6, 1e-5);
    const Problem pb = compile_problem(c.product);
    const auto feasible = find_feasible_sequence(pb);
    ASSERT_TRUE(feasible.witness.has_value());
    EXPECT_TRUE(is_feasible(pb, *feasible.witness));
}

TEST(CadImport, APartEnclosedOnFiveSidesLeavesThroughTheOpenOne) {
    ScratchDir dir;
    // A housing open towards +x; the insert touches its floor, walls and back.
    const auto housing = cut(box(0, 0, 0, 40, 40, 40), box(5, 5, 5, 41, 35, 35));
    const auto insert = box(5, 5, 5, 30, 35, 35);
    const CadImport c = import_parts(dir, {{"housing", housing}, {"insert", insert}});
    EXPECT_EQ(free_directions_of(c, 1), (std::set<Direction>{Direction::PlusX}));
    for (Direction d : all_directions) {
        if (d != Direction::PlusX) EXPECT_EQ(blockers(c, 1, d), (std::set<int>{0})) << to_string(d);
    }
}

TEST(CadImport, TouchingBlocksDoNotCollide) {
    ScratchDir dir;
    // a | b side by side, c on top of b only.
    const CadImport c = import_parts(dir, {{"a", box(0, 0, 0, 10, 10, 10)}, {"b", box(10, 0, 0, 20, 10, 10)},
                                           {"c", box(10, 0, 10, 20, 10, 20)}});
    std::set<Direction> a_free = six;
    a_free.erase(Direction::PlusX);
    EXPECT_EQ(free_directions_of(c, 0), a_free);
    EXPECT_EQ(blockers(c, 0, Direction::PlusX), (std::set<int>{1}));
    EXPECT_EQ(blockers(c, 1, Direction::PlusZ), (std::set<int>{2}));
    EXPECT_EQ(blockers(c, 1, Direction::MinusX), (std::set<int>{0}));
    EXPECT_EQ(c.product.contact[0][1], 1);
    EXPECT_EQ(c.product.contact[1][2], 1);
    // a and c touch along an edge only: within the tolerance, so in contact, and no collision.
    EXPECT_TRUE(blockers(c, 2, Direction::MinusX).empty());
    // With a gap of 1 mm and a tolerance of 0.1 mm, no contact.
    ScratchDir apart;
    const CadImport gap = import_parts(apart, {{"a", box(0, 0, 0, 10, 10, 10)}, {"b", box(11, 0, 0, 21, 10, 10)}});
    EXPECT_EQ(gap.product.contact[0][1], 0);
    EXPECT_EQ(blockers(gap, 0, Direction::PlusX), (std::set<int>{1}));
}

TEST(CadImport, BadFilesAreRefusedWithTheirReason) {
    ScratchDir dir;
    EXPECT_THROW(import_cad(dir.path("missing.step")), IoError);
    const std::string text = dir.write("text.step", "not a step file\n");
    try {
        import_cad(text);
        FAIL();
    } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("not a STEP file"), std::string::npos);
    }
    const std::string broken = dir.write("broken.step", "ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n#1=FOO(;\nENDSEC;\nEND-ISO-10303-21;\n");
    EXPECT_THROW(import_cad(broken), InputError);
    const auto cli = testing::run({"import-cad", text, "--out", dir.path("out.json")});
    EXPECT_EQ(cli.code, 2);
    EXPECT_NE(cli.err.find("text.step"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir.path("out.json")));
    CadImportOptions bad;
    bad.base_part = "no such part";
    if (std::filesystem::is_regular_file(as1_path)) EXPECT_THROW(import_cad(as1_path, bad), UsageError);
}

TEST(CadImport, AFileInMetresIsReadInMillimetres) {
    ScratchDir dir;
    const std::string mm = dir.path("mm.step");
    ASSERT_TRUE(testing::write_step_assembly(mm, "assembly", {{"a", box(0, 0, 0, 4, 2, 1)}, {"b", box(0, 0, 1, 4, 2, 1.5)}}));
    // The same numbers declared in metres (OpenCASCADE 7.6's XCAF writer always writes mm).
    std::string text = read_text_file(mm);
    const std::string millimetre = "SI_UNIT(.MILLI.,.METRE.)";
    ASSERT_NE(text.find(millimetre), std::string::npos);
    // Every representation context (one per part and the assembly's) declares its unit.
    for (auto at = text.find(millimetre); at != std::string::npos; at = text.find(millimetre, at))
        text.replace(at, millimetre.size(), "SI_UNIT($,.METRE.)");
    const std::string path = dir.write("metres.step", text);
    const CadImport c = import_cad(path);
    ASSERT_EQ(c.assembly.parts.size(), 2u);
    const Box3 b = c.assembly.parts[0].mesh.bounds();
    EXPECT_NEAR(b.extent(0), 4000.0, 1e-6);
    EXPECT_NEAR(b.extent(2), 1000.0, 1e-6);
    EXPECT_NEAR(c.assembly.parts[0].volume, 8e9, 1e3);
    EXPECT_EQ(blockers(c, 0, Direction::PlusZ), (std::set<int>{1}));
}

TEST(CadImport, AFileWithoutASolidIsRefused) {
    ScratchDir dir;
    const std::string path = dir.path("face.step");
    const TopoDS_Shape face = BRepBuilderAPI_MakeFace(gp_Pln(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 0, 10, 0, 10).Shape();
    ASSERT_TRUE(testing::write_step_assembly(path, "sheet", {{"sheet", face}}));
    try {
        import_cad(path);
        FAIL() << "a face alone was accepted";
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("no solid"), std::string::npos) << e.what();
    }
    EXPECT_EQ(testing::run({"check", path}).code, 2);
}

TEST(CadImport, TheFilesPartOrderDoesNotChangeTheRelations) {
    const auto hole = cylinder_z(30, 30, -20, 40, 5);
    const std::vector<testing::StepPart> parts{
        {"lower plate", cut(box(0, 0, 0, 60, 60, 10), hole)},
        {"upper plate", cut(box(0, 0, 10, 60, 60, 20), hole)},
        {"bolt", fuse(cylinder_z(30, 30, -8, 20, 5), cylinder_z(30, 30, 20, 25, 8))},
        {"nut", cut(box(22, 22, -5, 38, 38, 0), cylinder_z(30, 30, -6, 1, 5))}};
    const std::vector<int> order{3, 1, 0, 2};  // the file's k-th part is parts[order[k]]
    std::vector<testing::StepPart> shuffled;
    for (int k : order) shuffled.push_back(parts[static_cast<std::size_t>(k)]);
    ScratchDir a, b;
    CadImportOptions options;
    options.base_part = "lower plate";
    const CadImport first = import_parts(a, parts, options);
    const CadImport second = import_parts(b, shuffled, options);
    for (const auto& [d, m] : first.product.interference) {
        for (std::size_t i = 0; i < order.size(); ++i)
            for (std::size_t j = 0; j < order.size(); ++j) {
                const auto oi = static_cast<std::size_t>(order[i]), oj = static_cast<std::size_t>(order[j]);
                EXPECT_EQ(second.product.interference.at(d)[i][j], m[oi][oj]) << to_string(d);
                EXPECT_EQ(second.product.precedence[i][j], first.product.precedence[oi][oj]);
                EXPECT_EQ(second.product.contact[i][j], first.product.contact[oi][oj]);
            }
    }
}

// Corrupt files make OpenCASCADE's translators dereference missing entities; each must end in
// a clear error with exit code 2, never a crash of the process (this test would not return).
TEST(CadImport, ACorruptFileIsAnErrorNotACrash) {
    REQUIRE_AS1();
    ScratchDir dir;
    const std::string as1_text = read_text_file(as1_path);
    const std::vector<std::pair<std::string, std::string>> edits{
        {"#5625 = VECTOR('',#5626,1.);", ""},                                          // a vector referred to, gone
        {"#697 = EDGE_LOOP('',(#698,#721,#722,#723));", "#9697 = EDGE_LOOP('',(#698,#721,#722,#723));"},  // renumbered
        {"#320 = CARTESIAN_POINT(", "#320 = ;ARTESIAN_POINT("},                         // a point unreadable
    };
    for (std::size_t k = 0; k < edits.size(); ++k) {
        std::string text = as1_text;
        const auto at = text.find(edits[k].first);
        ASSERT_NE(at, std::string::npos) << edits[k].first;
        text.replace(at, edits[k].first.size(), edits[k].second);
        const std::string path = dir.write("corrupt" + std::to_string(k) + ".stp", text);
        const auto r = testing::run({"import-cad", path, "--out", dir.path("out.json")});
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir.path("out.json")));
    }
}

// ---------------------------------------------------------------- AS1

const CadImport& as1() {
    static const CadImport c = import_cad(as1_path);
    return c;
}

std::vector<int> parts_of(const CadImport& c, const std::string& fastener) {
    std::vector<int> out;
    for (std::size_t k = 0; k < c.product.parts.size(); ++k)
        if (c.product.parts[k].attributes.fastener_type == fastener) out.push_back(static_cast<int>(k));
    return out;
}

Vec3 centre(const CadPart& p) {
    const Box3 b = p.mesh.bounds();
    return {(b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2, (b.min[2] + b.max[2]) / 2};
}

std::string parent_path(const std::string& path) { return path.substr(0, path.rfind('/')); }

TEST(CadImportAs1, EighteenPartsWithTheFilesNamesAndItsProductTree) {
    REQUIRE_AS1();
    const CadImport& c = as1();
    ASSERT_EQ(c.product.size(), 18);
    EXPECT_EQ(c.assembly.root_name, "as1");
    std::map<std::string, int> definitions;
    for (const CadPart& p : c.assembly.parts) ++definitions[p.product_name];
    EXPECT_EQ(definitions, (std::map<std::string, int>{{"bolt", 6}, {"l-bracket", 2}, {"nut", 8}, {"plate", 1}, {"rod", 1}}));
    // Each part by its definition's name, numbered in the file's order where it repeats; the
    // instance path keeps the file's instance names.
    const int plate = part_index(c, "plate");
    EXPECT_EQ(c.assembly.parts[static_cast<std::size_t>(plate)].instance_path, "as1/plate_1");
    part_index(c, "rod");
    std::set<std::string> bolts, nuts;
    for (const CadPart& p : c.assembly.parts) {
        if (p.product_name == "bolt") bolts.insert(p.name);
        if (p.product_name == "nut") nuts.insert(p.name);
    }
    EXPECT_EQ(bolts, (std::set<std::string>{"bolt #1", "bolt #2", "bolt #3", "bolt #4", "bolt #5", "bolt #6"}));
    EXPECT_EQ(nuts.size(), 8u);
    EXPECT_EQ(nuts.count("nut #8"), 1u);
    // Instance names repeat under different parents (nut-bolt-assembly_2 in each bracket
    // assembly): their paths differ by the parent, and no sibling shares a name.
    std::set<std::string> paths;
    for (const CadPart& p : c.assembly.parts) paths.insert(p.instance_path);
    EXPECT_EQ(paths.size(), 18u);
    EXPECT_EQ(paths.count("as1/l-bracket-assembly_1/nut-bolt-assembly_2/bolt_1"), 1u);
    // The tree: two L-bracket assemblies of a bracket and three bolt-nut pairs, one rod assembly.
    ASSERT_EQ(c.product.subassemblies.size(), 3u);
    std::map<std::string, std::map<std::string, int>> contents;
    for (const Subassembly& s : c.product.subassemblies)
        for (int id : s.parts) ++contents[s.name][c.assembly.parts[static_cast<std::size_t>(id - 1)].product_name];
    EXPECT_EQ(contents["rod-assembly_1"], (std::map<std::string, int>{{"nut", 2}, {"rod", 1}}));
    for (const char* bracket : {"l-bracket-assembly_1", "l-bracket-assembly_2"})
        EXPECT_EQ(contents[bracket], (std::map<std::string, int>{{"bolt", 3}, {"l-bracket", 1}, {"nut", 3}}));
    int pairs = 0;
    for (const AssemblyNode& node : c.assembly.nodes) {
        if (node.name.rfind("nut-bolt-assembly", 0) != 0) continue;
        ++pairs;
        std::map<std::string, int> in_pair;
        for (const CadPart& p : c.assembly.parts)
            if (parent_path(p.instance_path) == node.path) ++in_pair[p.product_name];
        EXPECT_EQ(in_pair, (std::map<std::string, int>{{"bolt", 1}, {"nut", 1}})) << node.path;
    }
    EXPECT_EQ(pairs, 6);
    // The lowest level keeps the six bolt-nut pairs and the rod assembly instead; a bracket, the
    // only leaf of its level, belongs to none.
    CadImportOptions lowest;
    lowest.subassemblies = SubassemblyLevel::Lowest;
    EXPECT_EQ(import_cad(as1_path, lowest).product.subassemblies.size(), 7u);
}

TEST(CadImportAs1, EachNutLeavesAlongItsShaftAwayFromTheHeadOrTheRodsMiddle) {
    REQUIRE_AS1();
    const CadImport& c = as1();
    const std::vector<int> nuts = parts_of(c, "nut");
    ASSERT_EQ(nuts.size(), 8u);
    ASSERT_EQ(c.threaded.size(), 8u);
    for (int nut : nuts) {
        const auto joint = std::find_if(c.threaded.begin(), c.threaded.end(), [&](const ThreadedJoint& j) { return j.nut == nut; });
        ASSERT_NE(joint, c.threaded.end()) << c.assembly.parts[static_cast<std::size_t>(nut)].name;
        const int shaft = joint->shaft;
        // The shaft is the nut's own bolt (same bolt-nut pair) or the rod (same rod assembly).
        EXPECT_EQ(parent_path(c.assembly.parts[static_cast<std::size_t>(nut)].instance_path),
                  parent_path(c.assembly.parts[static_cast<std::size_t>(shaft)].instance_path));
        // Away from the shaft's middle, along the axis where the two centres differ most.
        const Vec3 a = centre(c.assembly.parts[static_cast<std::size_t>(nut)]);
        const Vec3 b = centre(c.assembly.parts[static_cast<std::size_t>(shaft)]);
        int axis = 0;
        for (int k = 1; k < 3; ++k)
            if (std::abs(a[k] - b[k]) > std::abs(a[axis] - b[axis])) axis = k;
        const Direction away = all_directions[static_cast<std::size_t>(2 * axis + (a[axis] > b[axis] ? 0 : 1))];
        const std::string name = c.assembly.parts[static_cast<std::size_t>(nut)].name;
        EXPECT_EQ(free_directions_of(c, nut), (std::set<Direction>{away})) << name;
        const bool on_rod = c.assembly.parts[static_cast<std::size_t>(shaft)].product_name == "rod";
        const Direction inwards = all_directions[static_cast<std::size_t>(static_cast<int>(away) ^ 1)];
        for (Direction d : all_directions) {
            if (d == away) continue;
            // The rod has no head: towards its middle a rod nut is stopped by the brackets'
            // walls (and the far nut), not by the rod (the "blocked by its rod" cannot
            // hold there).
            if (on_rod && d == inwards) {
                std::multiset<std::string> by;
                for (int j : blockers(c, nut, d)) by.insert(c.assembly.parts[static_cast<std::size_t>(j)].product_name);
                EXPECT_EQ(by, (std::multiset<std::string>{"l-bracket", "l-bracket", "nut"})) << name;
                continue;
            }
            EXPECT_TRUE(blockers(c, nut, d).count(shaft)) << name << " " << to_string(d);
        }
        // In assembly: after its shaft.
        EXPECT_EQ(c.product.precedence[static_cast<std::size_t>(nut)][static_cast<std::size_t>(shaft)], 1) << name;
    }
}

TEST(CadImportAs1, TheTwoBoltsUnderTheRodAreHeldByTheRodAlone) {
    REQUIRE_AS1();
    const CadImport& c = as1();
    const std::vector<int> bolts = parts_of(c, "bolt");
    ASSERT_EQ(bolts.size(), 6u);
    const int rod = part_index(c, "rod");
    const Box3 rod_box = c.assembly.parts[static_cast<std::size_t>(rod)].mesh.bounds();
    int under = 0;
    for (int bolt : bolts) {
        const Vec3 axis = centre(c.assembly.parts[static_cast<std::size_t>(bolt)]);
        const bool below_rod = axis[1] > rod_box.min[1] && axis[1] < rod_box.max[1];
        const auto up = blockers(c, bolt, Direction::PlusZ);
        if (below_rod) {
            ++under;
            EXPECT_EQ(up, (std::set<int>{rod})) << c.assembly.parts[static_cast<std::size_t>(bolt)].name;
        } else {
            EXPECT_TRUE(up.empty()) << c.assembly.parts[static_cast<std::size_t>(bolt)].name;
        }
    }
    EXPECT_EQ(under, 2);
}

TEST(CadImportAs1, ThePlateIsTheBaseAndAFeasibleSequenceExists) {
    REQUIRE_AS1();
    const CadImport& c = as1();
    const int plate = part_index(c, "plate");
    EXPECT_TRUE(c.product.parts[static_cast<std::size_t>(plate)].base);
    for (const Part& p : c.product.parts) {
        if (!p.base) EXPECT_EQ(c.product.precedence[static_cast<std::size_t>(p.id - 1)][static_cast<std::size_t>(plate)], 1);
    }
    const Problem pb = compile_problem(c.product);
    const auto feasible = find_feasible_sequence(pb);
    ASSERT_TRUE(feasible.witness.has_value()) << feasible.reason;
    EXPECT_EQ(feasible.witness->front(), plate);
    EXPECT_TRUE(is_feasible(pb, *feasible.witness));
}

TEST(CadImportAs1, TheMatricesDoNotDependOnThreadsOrPartOrder) {
    REQUIRE_AS1();
    const CadImport& c = as1();
    std::vector<TriangleMesh> meshes;
    for (const CadPart& p : c.assembly.parts) meshes.push_back(p.mesh);
    SweepOptions one;
    one.threads = 1;
    SweepOptions three;
    three.threads = 3;
    const auto serial = removal_interference(meshes, one);
    EXPECT_EQ(serial, removal_interference(meshes, three));
    EXPECT_EQ(serial, c.removal);
    // The parts reversed and shuffled: the same relations between the same parts.
    std::vector<int> order(meshes.size());
    std::iota(order.begin(), order.end(), 0);
    std::reverse(order.begin(), order.end());
    std::swap(order[2], order[9]);
    std::vector<TriangleMesh> permuted;
    for (int k : order) permuted.push_back(meshes[static_cast<std::size_t>(k)]);
    const auto shuffled = removal_interference(permuted, three);
    for (const auto& [d, m] : serial) {
        for (std::size_t i = 0; i < order.size(); ++i)
            for (std::size_t j = 0; j < order.size(); ++j)
                EXPECT_EQ(shuffled.at(d)[i][j], m[static_cast<std::size_t>(order[i])][static_cast<std::size_t>(order[j])]);
    }
    CadImportOptions single;
    single.threads = 1;
    EXPECT_EQ(product_to_json(import_cad(as1_path, single).product).dump(), product_to_json(c.product).dump());
}

}  // namespace
}  // namespace asmplan

namespace asmplan {
namespace {

TEST(CadImportCli, ImportCadWritesAProductThatChecksAndPlans) {
    REQUIRE_AS1();
    testing::ScratchDir dir;
    const std::string product = dir.path("as1.json");
    const auto imported = testing::run({"import-cad", as1_path, "--out", product, "--tolerance", "0.1"});
    ASSERT_EQ(imported.code, 0) << imported.err;
    EXPECT_NE(imported.out.find("18 parts"), std::string::npos);
    const Product p = read_product_file(product);
    EXPECT_EQ(p.size(), 18);
    EXPECT_EQ(p.provenance.at("tolerance_mm"), 0.1);
    EXPECT_EQ(p.provenance.at("threaded_joints").size(), 8u);
    EXPECT_EQ(testing::run({"check", product}).code, 0);
    // plan takes the STEP file itself, and writes a program that passes the checker.
    const auto plan = testing::run({"plan", as1_path, "--out", dir.path("plan")});
    ASSERT_EQ(plan.code, 0) << plan.err;
    const std::string job = dir.path("plan") + "/AS1_OC.JBI";
    ASSERT_TRUE(std::filesystem::exists(job));
    const auto checked = testing::run({"program", "--check", job});  // the INFORM checker of robot/jbi_reader
    EXPECT_EQ(checked.code, 0) << checked.out << checked.err;
    // Against the AS1 cell's GP7: every position reachable with its tool in the ///RCONF written.
    const auto on_arm =
        testing::run({"program", "--check", job, "--workcell", std::string(ASMPLAN_DATA_DIR) + "/workcells/as1-oc-214.json"});
    EXPECT_EQ(on_arm.code, 0) << on_arm.out << on_arm.err;
    EXPECT_NE(on_arm.out.find("reachable by the Yaskawa Motoman GP7 in the configuration written"), std::string::npos) << on_arm.out;
    // db import stores the derived product with its provenance.
    const std::string db = dir.path("store.db");
    ASSERT_EQ(testing::run({"db", "init", db}).code, 0);
    const auto stored = testing::run({"db", "import", db, as1_path});
    ASSERT_EQ(stored.code, 0) << stored.err;
    const auto exported = testing::run({"db", "export", db, "as1-oc-214"});
    ASSERT_EQ(exported.code, 0) << exported.err;
    EXPECT_NE(exported.out.find("asmplan import-cad"), std::string::npos);
    // No output replaces the input.
    EXPECT_EQ(testing::run({"import-cad", product, "--out", product}).code, 2);
    EXPECT_EQ(testing::run({"import-cad", as1_path, "--out", dir.path("x.json"), "--directions", "+q"}).code, 2);
}

}  // namespace
}  // namespace asmplan

namespace asmplan {
namespace {

// Tool selection on the imported AS1 with no hand edit: each nut (a 20 x 15 mm plate nut, so
// square with narrow flats of 15 mm) takes the bundled adjustable wrench, whose range is 6-24 mm;
// each plain-headed bolt is held across its 10 mm shank; the 4.2 kg plate and the 60 mm wide
// brackets exceed the bundled grippers, and the output says why.
TEST(CadImportCli, SelectToolsWorksOnTheImportedProduct) {
    REQUIRE_AS1();
    const auto r = testing::run({"select-tools", as1_path, "--json"});
    EXPECT_EQ(r.code, 1) << "not every part has a resource (the plate and brackets)";
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const CadImport& c = as1();
    int wrenched = 0, gripped = 0, unassigned = 0;
    for (const auto& p : j["parts"]) {
        const auto& part = c.product.parts[static_cast<std::size_t>(p["part"].get<int>() - 1)];
        const std::string chosen = p["chosen"].is_string() ? p["chosen"].get<std::string>() : "";
        if (part.attributes.fastener_type == "nut") {
            EXPECT_EQ(chosen, "adjustable wrench 6-24") << part.name;
            ++wrenched;
        } else if (part.attributes.fastener_type == "bolt" || part.name == "rod") {
            EXPECT_NE(chosen.find("gripper"), std::string::npos) << part.name;
            ++gripped;
        } else {
            EXPECT_TRUE(chosen.empty() || chosen == "NONE") << part.name;
            EXPECT_FALSE(p["rejections"].empty()) << part.name;
            ++unassigned;
        }
    }
    EXPECT_EQ(wrenched, 8);
    EXPECT_EQ(gripped, 7);
    EXPECT_EQ(unassigned, 3);
}

}  // namespace
}  // namespace asmplan
