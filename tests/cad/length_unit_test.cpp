// SPDX-License-Identifier: Apache-2.0
// Issue 29, item 6: the file's length unit is recorded, can be replaced (--unit), the file's up
// axis can be turned onto +z (--up), and a size implausible in the unit read is a warning. The
// Creo AS1 declares inches around millimetre values; read in millimetres it is the same
// assembly as the I-DEAS AS1, which declares millimetres.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "cad/cad_import.hpp"
#include "planning/cad_import.hpp"
#include "../support/cli_run.hpp"
#include "../support/step_builder.hpp"

namespace asmplan {
namespace {

using testing::box;
using testing::ScratchDir;

int index_of(const CadImport& c, const std::string& name) {
    for (std::size_t k = 0; k < c.assembly.parts.size(); ++k)
        if (c.assembly.parts[k].name == name) return static_cast<int>(k);
    ADD_FAILURE() << "no part " << name;
    return 0;
}

bool blocks(const CadImport& c, int k, Direction d, int j) {
    return c.removal.at(d)[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] == 1;
}

// A plate 100 x 100 x 10 mm and a block standing on it along +y: the file's up is +y.
std::string write_plate_and_block(const ScratchDir& dir) {
    const std::string path = dir.path("y_up.step");
    EXPECT_TRUE(testing::write_step_assembly(path, "y_up",
                                             {{"plate", box(0, 0, 0, 100, 10, 100)}, {"block", box(20, 10, 20, 40, 30, 40)}}));
    return path;
}

TEST(LengthUnit, TheFileAxisThatIsUpIsTurnedOntoPlusZ) {
    ScratchDir dir;
    const std::string path = write_plate_and_block(dir);
    CadImportOptions options;
    options.mesh.up = Direction::PlusY;
    const CadImport c = import_cad(path, options);
    const int plate = index_of(c, "plate"), block = index_of(c, "block");
    // Turned, the block stands on the plate along +z: it leaves upwards, the plate holds it below.
    EXPECT_FALSE(blocks(c, block, Direction::PlusZ, plate));
    EXPECT_TRUE(blocks(c, block, Direction::MinusZ, plate));
    const Box3 b = c.assembly.parts[static_cast<std::size_t>(block)].mesh.bounds();
    const Box3 p = c.assembly.parts[static_cast<std::size_t>(plate)].mesh.bounds();
    EXPECT_NEAR(b.min[2], p.max[2], 0.05);
    EXPECT_NEAR(b.extent(2), 20, 0.05);
    EXPECT_NEAR(p.extent(2), 10, 0.05);  // the plate's 10 mm thickness was along y
    // Not turned, +y is where it leaves.
    const CadImport unturned = import_cad(path);
    EXPECT_TRUE(blocks(unturned, block, Direction::MinusY, plate));
    EXPECT_FALSE(blocks(unturned, block, Direction::PlusZ, plate));
}

TEST(LengthUnit, AUnitGivenInPlaceOfTheFilesScalesEveryPartAndItsPlacement) {
    ScratchDir dir;
    const std::string path = write_plate_and_block(dir);
    const testing::CliResult mm = testing::run({"import-cad", path, "--out", dir.path("mm.json"), "--json"});
    ASSERT_EQ(mm.code, 0) << mm.err;
    const nlohmann::json in_mm = nlohmann::json::parse(mm.out);
    EXPECT_EQ(in_mm["length_unit"], "the file's unit: millimetre");
    EXPECT_TRUE(in_mm["warnings"].empty());
    const testing::CliResult inch =
        testing::run({"import-cad", path, "--out", dir.path("in.json"), "--json", "--unit", "in", "--up", "+y"});
    ASSERT_EQ(inch.code, 0) << inch.err;
    const nlohmann::json in_inches = nlohmann::json::parse(inch.out);
    EXPECT_EQ(in_inches["length_unit"], "values read as inch (25.4 mm) (the unit option), where the file declares millimetre");
    // 100 inches across is 2.54 m; the plate, 100 x 100 x 10 in of steel (7.85e-6 kg/mm^3 x
    // 1e5 x 16,387.064 mm^3), 12,864 kg.
    ASSERT_EQ(in_inches["warnings"].size(), 1u);
    const std::string warning = in_inches["warnings"][0];
    EXPECT_NE(warning.find("2.54 m across"), std::string::npos) << warning;
    EXPECT_NE(warning.find("'plate', weighs 12864 kg"), std::string::npos) << warning;
    // The product's sizes and mounting positions are 25.4 times the millimetre ones.
    const nlohmann::json product = nlohmann::json::parse(testing::file_text(dir.path("in.json")));
    const nlohmann::json product_mm = nlohmann::json::parse(testing::file_text(dir.path("mm.json")));
    ASSERT_EQ(product["parts"].size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        const nlohmann::json& a = product["parts"][k]["attributes"];
        const nlohmann::json& b = product_mm["parts"][k]["attributes"];
        EXPECT_NEAR(a["mass"].get<double>(), b["mass"].get<double>() * 25.4 * 25.4 * 25.4, 1e-3 * a["mass"].get<double>());
        std::array<double, 3> sizes{a["length"], a["breadth"], a["height"]}, sizes_mm{b["length"], b["breadth"], b["height"]};
        std::sort(sizes.begin(), sizes.end());
        std::sort(sizes_mm.begin(), sizes_mm.end());
        for (int s = 0; s < 3; ++s)
            EXPECT_NEAR(sizes[static_cast<std::size_t>(s)], 25.4 * sizes_mm[static_cast<std::size_t>(s)], 0.05);
    }
    // The block's centre from the plate's: (-20, 15, -20) in the file; turned (+y up) and in
    // inches, 25.4 times (-20, 20, 15) (a quarter turn about x takes y to z and z to -y).
    const nlohmann::json& block = product["parts"][0]["name"] == "block" ? product["parts"][0] : product["parts"][1];
    const std::array<double, 3> expected{-20 * 25.4, 20 * 25.4, 15 * 25.4};
    for (std::size_t a = 0; a < 3; ++a) EXPECT_NEAR(block["mounting"][0][a].get<double>(), expected[a], 0.01) << a;
    EXPECT_EQ(testing::run({"import-cad", path, "--out", dir.path("x.json"), "--unit", "furlong"}).code, 2);
    EXPECT_EQ(testing::run({"import-cad", path, "--out", dir.path("x.json"), "--up", "up"}).code, 2);
}

double total_volume(const CadImport& c) {
    double v = 0;
    for (const CadPart& p : c.assembly.parts) v += p.volume;
    return v;
}

std::array<double, 3> sorted_extents(const CadImport& c) {
    Box3 whole;
    for (const CadPart& p : c.assembly.parts)
        for (const Vec3& v : p.mesh.vertices) whole.add(v);
    std::array<double, 3> e{whole.extent(0), whole.extent(1), whole.extent(2)};
    std::sort(e.begin(), e.end());
    return e;
}

// The Creo AS1 declares inches: read so it is 4.57 m long, and said to be implausible; read in
// millimetres it has the I-DEAS AS1's volume and extents. Skipped under the sanitizers (the
// Creo file takes a minute there).
TEST(LengthUnit, TheCreoAs1ReadInMillimetresIsTheIdeasAs1) {
    if (std::getenv("ASMPLAN_SANITIZER_SUBSET") != nullptr) GTEST_SKIP() << "the Creo file is slow under the sanitizers";
    const std::string creo = std::string(ASMPLAN_SHARED_DIR) + "/cad/real/as1_pe_203.stp";
    const std::string ideas = std::string(ASMPLAN_SHARED_DIR) + "/cad/real/occt_trj7_as1-id-214.stp";
    if (!std::filesystem::is_regular_file(creo) || !std::filesystem::is_regular_file(ideas))
        GTEST_SKIP() << "the AS1 files of ../shared/cad/real are absent";
    const CadImport as_declared = import_cad(creo);
    ASSERT_EQ(as_declared.warnings.size(), 1u);
    EXPECT_NE(as_declared.warnings[0].find("read in inch (25.4 mm)"), std::string::npos) << as_declared.warnings[0];
    CadImportOptions in_mm;
    in_mm.mesh.length_unit_mm = 1;
    const CadImport creo_mm = import_cad(creo, in_mm);
    EXPECT_TRUE(creo_mm.warnings.empty());
    const CadImport ideas_mm = import_cad(ideas);
    EXPECT_TRUE(ideas_mm.warnings.empty());
    EXPECT_NEAR(total_volume(as_declared), total_volume(creo_mm) * 25.4 * 25.4 * 25.4, 1e-6 * total_volume(as_declared));
    EXPECT_NEAR(total_volume(creo_mm), total_volume(ideas_mm), 0.01 * total_volume(ideas_mm));
    const auto creo_extents = sorted_extents(creo_mm), ideas_extents = sorted_extents(ideas_mm);
    for (std::size_t a = 0; a < 3; ++a) EXPECT_NEAR(creo_extents[a], ideas_extents[a], 0.5) << a;
}

}  // namespace
}  // namespace asmplan
