// SPDX-License-Identifier: Apache-2.0
// Issue 29, item 2: parts that overlap in the assembled state. Assemblies written here with
// OpenCASCADE, each with the answer that follows from its dimensions: an M5 screw in a hole
// modelled at the thread's minor diameter (4.134 mm, ISO 724), a dowel pressed into a block, a
// block sunk 2 mm into a plate (a modelling error), a block sunk 0.2 mm (contact), a block
// inside another.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "cad/cad_import.hpp"
#include "../support/cli_run.hpp"
#include "../support/step_builder.hpp"

namespace asmplan {
namespace {

using testing::box;
using testing::cut;
using testing::cylinder_z;
using testing::fuse;
using testing::ScratchDir;

struct Imported {
    CadImport c;
    std::map<std::string, int> index;
    bool blocks(const std::string& part, Direction d, const std::string& other) const {
        return c.removal.at(d)[static_cast<std::size_t>(index.at(part))][static_cast<std::size_t>(index.at(other))] == 1;
    }
};

Imported import(const ScratchDir& dir, const std::vector<StepPart>& parts) {
    const std::string path = dir.path("overlap.step");
    EXPECT_TRUE(testing::write_step_assembly(path, "overlap", parts));
    Imported out{import_cad(path), {}};
    for (std::size_t k = 0; k < out.c.assembly.parts.size(); ++k) out.index[out.c.assembly.parts[k].name] = static_cast<int>(k);
    return out;
}

const Overlap* overlap_of(const Imported& m, const std::string& a, const std::string& b) {
    for (const Overlap& o : m.c.overlaps) {
        const std::set<int> pair{o.first, o.second};
        if (pair == std::set<int>{m.index.at(a), m.index.at(b)}) return &o;
    }
    return nullptr;
}

// A plate 40 x 40 x 10 with a through hole at the M5 minor diameter; the screw's shank (5 mm)
// fills it and its head (8 mm, 3.5 mm high) sits on the plate.
TEST(Overlaps, AScrewInAHoleAtTheMinorDiameterIsAThreadAndGoesInAlongItsAxis) {
    ScratchDir dir;
    const double minor_radius = 4.134 / 2;
    const Imported m = import(dir, {{"plate", cut(box(0, 0, 0, 40, 40, 10), cylinder_z(20, 20, -1, 11, minor_radius))},
                                    {"screw_M5", fuse(cylinder_z(20, 20, 0, 10, 2.5), cylinder_z(20, 20, 10, 13.5, 4))}});
    ASSERT_EQ(m.c.overlaps.size(), 1u);
    const Overlap* o = overlap_of(m, "plate", "screw_M5");
    ASSERT_NE(o, nullptr);
    EXPECT_EQ(o->kind, OverlapKind::Thread);
    EXPECT_EQ(o->first, m.index.at("screw_M5"));
    EXPECT_NEAR(2 * o->shaft_radius, 5, 0.05);
    EXPECT_NEAR(2 * o->hole_radius, 4.134, 0.05);
    EXPECT_NEAR(std::abs(o->axis[2]), 1, 1e-6);
    // The overlap is the ring between the diameters over the plate's 10 mm, less half the
    // tolerance off each face: pi (2.45^2 - 2.117^2) x 9.9 = 47.3 mm^3.
    EXPECT_NEAR(o->volume, 3.14159265 * (2.45 * 2.45 - 2.117 * 2.117) * 9.9, 0.05 * 47.3);
    // Out along +z it is free; the head stops it along -z, the thread sideways.
    EXPECT_FALSE(m.blocks("screw_M5", Direction::PlusZ, "plate"));
    EXPECT_TRUE(m.blocks("screw_M5", Direction::MinusZ, "plate"));
    for (Direction d : {Direction::PlusX, Direction::MinusX, Direction::PlusY, Direction::MinusY})
        EXPECT_TRUE(m.blocks("screw_M5", d, "plate")) << to_string(d);
    // The product: the screw goes in along -z after the plate, and can be assembled.
    const Part& screw = m.c.product.parts[static_cast<std::size_t>(m.index.at("screw_M5"))];
    EXPECT_EQ(screw.directions, std::vector<Direction>{Direction::MinusZ});
    EXPECT_EQ(
        m.c.product.precedence[static_cast<std::size_t>(m.index.at("screw_M5"))][static_cast<std::size_t>(m.index.at("plate"))],
        1);
    EXPECT_EQ(screw.operation, "screw");
}

// A dowel of 6.3 mm pressed through a 6 mm hole of a block 20 mm thick, standing out 5 mm on
// each side: a press fit, free along its axis both ways.
TEST(Overlaps, APressFittedPinSlidesAlongItsAxisOnly) {
    ScratchDir dir;
    const Imported m = import(dir, {{"block", cut(box(0, 0, 0, 30, 30, 20), cylinder_z(15, 15, -1, 21, 3))},
                                    {"dowel", cylinder_z(15, 15, -5, 25, 3.15)}});
    ASSERT_EQ(m.c.overlaps.size(), 1u);
    EXPECT_EQ(m.c.overlaps[0].kind, OverlapKind::PressFit);
    EXPECT_FALSE(m.blocks("dowel", Direction::PlusZ, "block"));
    EXPECT_FALSE(m.blocks("dowel", Direction::MinusZ, "block"));
    EXPECT_TRUE(m.blocks("dowel", Direction::PlusX, "block"));
    EXPECT_TRUE(m.blocks("dowel", Direction::MinusY, "block"));
}

// A block 20 x 20 x 20 sunk 2 mm into a plate 10 mm thick: no fit, thicker than the overlap
// tolerance, so a defect with its volume, and the pair decided with both parts shrunk by the
// depth: the block leaves upwards, the product is feasible.
TEST(Overlaps, ARealOverlapIsReportedWithItsVolumeAndDoesNotBlockTheProduct) {
    ScratchDir dir;
    const Imported m = import(dir, {{"plate", box(0, 0, 0, 60, 60, 10)}, {"block", box(20, 20, 8, 40, 40, 28)}});
    const Overlap* o = overlap_of(m, "plate", "block");
    ASSERT_NE(o, nullptr);
    EXPECT_EQ(o->kind, OverlapKind::Defect);
    // Both shrunk by 0.05 mm: 19.9 x 19.9 x 1.9 mm.
    EXPECT_NEAR(o->volume, 19.9 * 19.9 * 1.9, 0.01 * 752.4);
    EXPECT_NEAR(o->depth, 2.0, 0.1);
    EXPECT_FALSE(m.blocks("block", Direction::PlusZ, "plate"));
    EXPECT_TRUE(m.blocks("block", Direction::MinusZ, "plate"));
    // The summary lists it, and check finds a sequence.
    const std::string path = dir.path("overlap.step");
    const testing::CliResult imported = testing::run({"import-cad", path, "--out", dir.path("overlap.json"), "--json"});
    ASSERT_EQ(imported.code, 0) << imported.err;
    const nlohmann::json summary = nlohmann::json::parse(imported.out);
    ASSERT_EQ(summary["overlaps"].size(), 1u);
    EXPECT_EQ(summary["overlaps"][0]["class"], "defect");
    EXPECT_EQ(testing::run({"check", dir.path("overlap.json")}).code, 0);
    // With the overlap tolerance above its depth, the same overlap is contact.
    const testing::CliResult lenient =
        testing::run({"import-cad", path, "--out", dir.path("lenient.json"), "--json", "--overlap-tolerance", "2.5"});
    ASSERT_EQ(lenient.code, 0) << lenient.err;
    EXPECT_EQ(nlohmann::json::parse(lenient.out)["overlaps"][0]["class"], "contact");
}

TEST(Overlaps, AThinOverlapIsContactAndAPartInsideAnotherBlocksNeitherWay) {
    ScratchDir dir;
    const Imported thin = import(dir, {{"plate", box(0, 0, 0, 60, 60, 10)}, {"block", box(20, 20, 9.8, 40, 40, 30)}});
    const Overlap* o = overlap_of(thin, "plate", "block");
    ASSERT_NE(o, nullptr);
    EXPECT_EQ(o->kind, OverlapKind::Contact);
    EXPECT_NEAR(o->depth, 0.2, 0.06);
    EXPECT_FALSE(thin.blocks("block", Direction::PlusZ, "plate"));
    EXPECT_TRUE(thin.blocks("block", Direction::MinusZ, "plate"));

    ScratchDir other;
    const Imported inside = import(other, {{"housing", box(0, 0, 0, 50, 50, 50)}, {"core", box(20, 20, 20, 30, 30, 30)}});
    o = overlap_of(inside, "housing", "core");
    ASSERT_NE(o, nullptr);
    EXPECT_EQ(o->kind, OverlapKind::Defect);
    EXPECT_EQ(o->depth, 0);
    EXPECT_NEAR(o->volume, 9.9 * 9.9 * 9.9, 0.02 * 970);
    for (Direction d : all_directions) {
        EXPECT_FALSE(inside.blocks("core", d, "housing")) << to_string(d);
        EXPECT_FALSE(inside.blocks("housing", d, "core")) << to_string(d);
    }
}

}  // namespace
}  // namespace asmplan
