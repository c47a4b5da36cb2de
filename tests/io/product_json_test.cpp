// SPDX-License-Identifier: Apache-2.0
// Reading, writing and the CSV form of the precedence matrix.
#include "io/product_json.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "io/csv.hpp"
#include "util/file.hpp"
#include "util/errors.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

const std::vector<std::string> bundled{"motor_drive", "punching_machine", "fourteen_component", "eccentric_milling",
                                       "wall_rack", "rocker_arm"};

TEST(ProductJson, EveryBundledProductLoadsAndHasProvenance) {
    for (const auto& name : bundled) {
        const Product p = read_product_file(testing::product_path(name));
        EXPECT_EQ(p.name, name);
        EXPECT_TRUE(p.provenance.contains("source")) << name;
        EXPECT_TRUE(p.provenance.contains("gaps")) << name;
    }
}

TEST(ProductJson, BundledSizesMatchThePapers) {
    EXPECT_EQ(read_product_file(testing::product_path("motor_drive")).size(), 12);
    EXPECT_EQ(read_product_file(testing::product_path("punching_machine")).size(), 16);
    EXPECT_EQ(read_product_file(testing::product_path("fourteen_component")).size(), 14);
    EXPECT_EQ(read_product_file(testing::product_path("eccentric_milling")).size(), 10);
    EXPECT_EQ(read_product_file(testing::product_path("wall_rack")).size(), 8);
    EXPECT_EQ(read_product_file(testing::product_path("rocker_arm")).size(), 20);
}

TEST(ProductJson, FourteenComponentMarksItsDirectionsAsReconstructed) {
    const Product p = read_product_file(testing::product_path("fourteen_component"));
    ASSERT_TRUE(p.provenance.contains("reconstructed"));
    EXPECT_NE(p.provenance["reconstructed"][0].get<std::string>().find("RECONSTRUCTION"), std::string::npos);
}

TEST(ProductJson, WriteThenReadGivesTheSameProduct) {
    const auto dir = std::filesystem::temp_directory_path() / "asmplan_json_test";
    std::filesystem::create_directories(dir);
    for (const auto& name : bundled) {
        const Product p = read_product_file(testing::product_path(name));
        const std::string out = (dir / (name + ".json")).string();
        write_product_file(out, p);
        const Product q = read_product_file(out);
        EXPECT_EQ(product_to_json(p), product_to_json(q)) << name;
    }
    std::filesystem::remove_all(dir);
}

TEST(ProductJson, PrecedenceFromCsvAsThePapersCodeReadsIt) {
    const IntMatrix csv = read_matrix_csv(std::string(ASMPLAN_DATA_DIR) + "/products/motor_drive_precedence.csv");
    const Product p = read_product_file(testing::product_path("motor_drive"));
    EXPECT_EQ(csv, p.precedence);
    // A product file may name the CSV instead of holding the matrix.
    const auto dir = std::filesystem::temp_directory_path() / "asmplan_csv_test";
    std::filesystem::create_directories(dir);
    write_text_file_atomic((dir / "pm.csv").string(), "0,0\n1,0\n");
    write_text_file_atomic((dir / "p.json").string(), R"({"parts": [{"id": 1}, {"id": 2}], "precedence": "pm.csv"})");
    const Product q = read_product_file((dir / "p.json").string());
    EXPECT_EQ(q.precedence, (IntMatrix{{0, 0}, {1, 0}}));
    std::filesystem::remove_all(dir);
}

TEST(ProductJson, CsvErrorsNameLineAndColumn) {
    try {
        parse_matrix_csv("0,0\n1,x\n", "pm.csv");
        FAIL();
    } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("pm.csv:2:3: cell 'x' is not an integer"), std::string::npos) << e.what();
    }
}

TEST(ProductJson, MissingFileIsAnIoError) {
    try {
        read_product_file("/nonexistent/p.json");
        FAIL();
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/p.json: cannot open"), std::string::npos);
    }
}

TEST(ProductJson, WrongFormatVersionIsRefused) {
    try {
        parse_product(R"({"format": "asmplan-product", "version": 9, "parts": [{"id": 1}], "precedence": [[0]]})", "v.json");
        FAIL();
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("v.json: version: format version 9 is not supported"), std::string::npos);
    }
}

}  // namespace
}  // namespace asmplan

namespace asmplan {
namespace {

// `generate -n 4096 --interference` wrote a 310 MB file that every reader refuses (256 MiB):
// a product is never written larger than a reader takes. The bound is the readers' own,
// here lowered to a size the bundled motor drive passes.
TEST(ProductFile, NoProductIsWrittenLargerThanAReaderTakes) {
    const Product motor = read_product_file(testing::product_path("motor_drive"));
    const std::string text = product_file_text(motor);
    EXPECT_EQ(parse_product(text, "again.json").precedence, motor.precedence);
    EXPECT_NO_THROW(product_file_text(motor, text.size()));
    try {
        product_file_text(motor, text.size() - 1);
        FAIL() << "a product larger than the limit was accepted";
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("asmplan reads files of at most"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace asmplan
