// SPDX-License-Identifier: Apache-2.0
// Issue 29, item 6: parts named as users know them. A part is called by its definition's name,
// numbered where it repeats; a name OpenCASCADE or a CAD system made up (=>[0:1:1:3], SOLID,
// NAUO19) is passed over; any Unicode the file carries is kept; a file in an 8-bit code page is
// read with the code page given, and said to be garbled without it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "cad/cad_import.hpp"
#include "../support/cli_run.hpp"
#include "../support/step_builder.hpp"

namespace asmplan {
namespace {

using testing::box;
using testing::ScratchDir;

std::vector<std::string> names_of(const CadImport& c) {
    std::vector<std::string> out;
    for (const CadPart& p : c.assembly.parts) out.push_back(p.name);
    return out;
}

TEST(PartNames, UnicodeNamesSurviveAndRepeatedDefinitionsAreNumbered) {
    ScratchDir dir;
    const std::string path = dir.path("unicode.step");
    // Names in UTF-8: Cyrillic, Greek, a CJK name and a degree sign.
    ASSERT_TRUE(testing::write_step_assembly(path, "Сборка",
                                             {{"Основание", box(0, 0, 0, 100, 100, 10)},
                                              {"βάση 90°", box(0, 0, 10, 20, 20, 30)},
                                              {"螺母", box(40, 0, 10, 60, 20, 30)},
                                              {"螺母", box(70, 0, 10, 90, 20, 30)}}));
    const CadImport c = import_cad(path);
    EXPECT_EQ(names_of(c), (std::vector<std::string>{"Основание", "βάση 90°", "螺母 #1", "螺母 #2"}));
    EXPECT_EQ(c.assembly.root_name, "Сборка");
    EXPECT_TRUE(c.warnings.empty());
    // The product file and check carry them as they are.
    const testing::CliResult imported = testing::run({"import-cad", path, "--out", dir.path("unicode.json")});
    ASSERT_EQ(imported.code, 0) << imported.err;
    const nlohmann::json product = nlohmann::json::parse(testing::file_text(dir.path("unicode.json")));
    EXPECT_EQ(product["parts"][2]["name"], "螺母 #1");
    EXPECT_EQ(testing::run({"check", dir.path("unicode.json")}).code, 0);
    EXPECT_EQ(testing::run({"import-cad", path, "--out", dir.path("x.json"), "--codepage", "klingon"}).code, 2);
}

std::string real(const std::string& name) { return std::string(ASMPLAN_SHARED_DIR) + "/cad/real/" + name; }

// The Creo AS1 names each solid "=>[...]" with its definition "SOLID", inside a component
// named for the part; the CATIA file names nothing but its root.
TEST(PartNames, MadeUpNamesArePassedOverForTheComponentsName) {
    if (std::getenv("ASMPLAN_SANITIZER_SUBSET") != nullptr) GTEST_SKIP() << "the Creo file is slow under the sanitizers";
    if (!std::filesystem::is_regular_file(real("as1_pe_203.stp"))) GTEST_SKIP() << "../shared/cad/real is absent";
    const CadImport creo = import_cad(real("as1_pe_203.stp"));
    std::multiset<std::string> definitions;
    for (const CadPart& p : creo.assembly.parts) definitions.insert(p.product_name);
    EXPECT_EQ(definitions.count("BOLT"), 6u);
    EXPECT_EQ(definitions.count("NUT"), 8u);
    EXPECT_EQ(definitions.count("PLATE"), 1u);
    const std::vector<std::string> listed = names_of(creo);
    const std::set<std::string> names(listed.begin(), listed.end());
    EXPECT_EQ(names.size(), 18u);
    EXPECT_EQ(names.count("BOLT #6"), 1u);
    // With the names, the fastener guess finds AS1's six bolts and eight nuts, as in the
    // OpenCASCADE file.
    int bolts = 0, nuts = 0;
    for (const Part& p : creo.product.parts) {
        bolts += p.attributes.fastener_type == "bolt";
        nuts += p.attributes.fastener_type == "nut";
    }
    EXPECT_EQ(bolts, 6);
    EXPECT_EQ(nuts, 8);
    const CadImport catia = import_cad(real("occt_trj3_s1-db-214.stp"));
    for (const std::string& name : names_of(catia)) EXPECT_EQ(name.rfind("part #", 0), 0u) << name;
}

TEST(PartNames, AFileInAWindowsCodePageIsReadWithIt) {
    if (std::getenv("ASMPLAN_SANITIZER_SUBSET") != nullptr)
        GTEST_SKIP() << "two reads of 5 s, ten times that under the sanitizers";
    const std::string path = real("occt_bug31670_russian.stp");
    if (!std::filesystem::is_regular_file(path)) GTEST_SKIP() << "../shared/cad/real is absent";
    const CadImport garbled = import_cad(path);
    ASSERT_FALSE(garbled.warnings.empty());
    EXPECT_NE(garbled.warnings[0].find("not UTF-8"), std::string::npos);
    CadImportOptions cp1251;
    cp1251.mesh.codepage = "cp1251";
    const CadImport read = import_cad(path, cp1251);
    EXPECT_TRUE(read.warnings.empty());
    // The file's PRODUCT names, bytes D4 E5 F2 ... in CP1251, are "Дет1" ... "Дет8"; its root
    // "Сборка1" ("assembly 1").
    EXPECT_EQ(read.assembly.root_name, "Сборка1");
    for (const std::string& name : names_of(read)) EXPECT_EQ(name.rfind("Дет", 0), 0u) << name;
    EXPECT_EQ(names_of(read).size(), 17u);
}

}  // namespace
}  // namespace asmplan
