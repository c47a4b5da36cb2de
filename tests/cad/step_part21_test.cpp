// SPDX-License-Identifier: Apache-2.0
// The STEP bounds (cad/step_part21.hpp): every real file of ../shared/cad passes with the unit
// its README gives; each hostile case of issue 31 (nesting, NaN and huge numbers, scales, units
// with bogus prefixes, non-length names, zero and negative factors, a kilometre or a nanometre
// unit, missing and doubled entities) is refused with its line and entity.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "cad/step_part21.hpp"
#include "util/errors.hpp"
#include "util/file.hpp"

namespace asmplan {
namespace {

// A file of one box-shaped set of points, 40 x 20 x 10 units, in the given length unit.
std::string box_file(const std::string& length_unit, const std::string& extra = "", const std::string& corner = "40.,20.,10.") {
    return "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('a box'),'2;1');\nFILE_NAME('box.stp','2026-12-23',(''),(''),'','','');\n"
           "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n"
           "#1 = CARTESIAN_POINT('',(0.,0.,0.));\n"
           "#2 = CARTESIAN_POINT('',(" +
           corner +
           "));\n"
           "#3 = " +
           length_unit +
           ";\n"
           "#4 = ( NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.RADIAN.) );\n"
           "#5 = UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(1.E-07),#3,'distance_accuracy_value','');\n"
           "#6 = CIRCLE('',#7,5.);\n#7 = AXIS2_PLACEMENT_3D('',#1,$,$);\n" +
           extra + "ENDSEC;\nEND-ISO-10303-21;\n";
}

const std::string millimetre = "( LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.) )";

std::string refusal(const std::string& text) {
    try {
        scan_step_part21(text, "t.stp");
    } catch (const ParseError& e) {
        return e.what();
    }
    return "accepted";
}

#define EXPECT_REFUSED(text, words)                             \
    do {                                                        \
        const std::string said = refusal(text);                 \
        EXPECT_NE(said, "accepted") << (words);                 \
        EXPECT_NE(said.find(words), std::string::npos) << said; \
        EXPECT_EQ(said.rfind("t.stp:", 0), 0u) << said;         \
    } while (false)

TEST(StepPart21, AWellFormedFileGivesItsUnitAndSize) {
    const StepScan mm = scan_step_part21(box_file(millimetre), "box.stp");
    EXPECT_EQ(mm.entities, 7u);
    ASSERT_EQ(mm.length_units_mm, std::vector<double>{1.0});
    EXPECT_DOUBLE_EQ(mm.extent_mm, 40.0);
    const StepScan metre =
        scan_step_part21(box_file("( LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT($,.METRE.) )", "", "0.04,0.02,0.01"), "m.stp");
    ASSERT_EQ(metre.length_units_mm, std::vector<double>{1000.0});
    EXPECT_NEAR(metre.extent_mm, 40.0, 1e-9);
    // An inch as a conversion of the millimetre: 25.4 mm (ISO 10303-41 conversion_based_unit).
    const std::string inch = "( CONVERSION_BASED_UNIT('INCH',#8) LENGTH_UNIT() NAMED_UNIT(#9) )";
    const std::string defs =
        "#8 = ( LENGTH_MEASURE_WITH_UNIT() MEASURE_WITH_UNIT(LENGTH_MEASURE(25.4),#10) );\n"
        "#9 = DIMENSIONAL_EXPONENTS(1.,0.,0.,0.,0.,0.,0.);\n#10 = " +
        millimetre + ";\n";
    const StepScan inches = scan_step_part21(box_file(inch, defs, "1.,0.5,0.25"), "in.stp");
    EXPECT_EQ(inches.length_units_mm, (std::vector<double>{1.0, 25.4}));
}

TEST(StepPart21, NestingBeyondItsBoundIsRefusedWithoutRecursion) {
    // 200,000 levels overflowed OpenCASCADE's parser (and the Python interpreter with it).
    const std::string deep = "#8 = CARTESIAN_POINT('',(" + std::string(200000, '(') + std::string(200000, ')') + "));\n";
    EXPECT_REFUSED(box_file(millimetre, deep), "nested more than 64 deep");
}

TEST(StepPart21, NumbersMustBeFiniteAndOfAModelsSize) {
    EXPECT_REFUSED(box_file(millimetre, "", "1.E400,0.,0."), "beyond the range of a double");
    EXPECT_NO_THROW(scan_step_part21(box_file(millimetre, "", "40.,1.E-400,10."), "t.stp"));  // below a double: zero
    EXPECT_REFUSED(box_file(millimetre, "", "NAN,0.,0."), "is not a parameter");
    EXPECT_REFUSED(box_file(millimetre, "", "4.E12,0.,0."), "larger than any a CAD model holds");
    // A point 2e8 units away in a millimetre file: 200 km.
    EXPECT_REFUSED(box_file(millimetre, "", "2.E8,0.,0."), "2e+08 mm from the origin");
    EXPECT_REFUSED(box_file(millimetre, "#8 = CIRCLE('',#7,3.E8);\n"), "a radius or length of 3e+08 mm");
    EXPECT_REFUSED(box_file(millimetre, "#8 = CARTESIAN_TRANSFORMATION_OPERATOR_3D('','',$,$,#1,1.E5,$);\n"),
                   "a transformation's scale of 100000");
    EXPECT_REFUSED(box_file(millimetre, "#8 = CARTESIAN_TRANSFORMATION_OPERATOR_3D('','',$,$,#1,0.,$);\n"),
                   "a transformation's scale of 0");
}

TEST(StepPart21, EveryUnitCaseIsDecided) {
    EXPECT_REFUSED(box_file("( LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLIPEDE.,.METRE.) )"), ".MILLIPEDE. is not an SI prefix");
    EXPECT_REFUSED(box_file("( LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT($,.SECOND.) )"), "a LENGTH_UNIT in .SECOND.");
    EXPECT_REFUSED(box_file("( LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT($,.FURLONG.) )"), "not an SI unit name");
    // 400,000 km wide.
    EXPECT_REFUSED(box_file("( LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.KILO.,.METRE.) )", "", "4.E5,20.,10."), "mm from the origin");
    // 40 nm wide.
    EXPECT_REFUSED(box_file("( LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.NANO.,.METRE.) )"), "less than 0.01 mm");
    for (const std::string factor : {"0.", "-25.4", "1.E-30"}) {
        const std::string inch = "( CONVERSION_BASED_UNIT('INCH',#8) LENGTH_UNIT() NAMED_UNIT(*) )";
        const std::string defs = "#8 = LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(" + factor + "),#9);\n#9 = " + millimetre + ";\n";
        EXPECT_REFUSED(box_file(inch, defs), "the conversion factor");
    }
    // A length converted from an angle.
    const std::string odd = "( CONVERSION_BASED_UNIT('ODD',#8) LENGTH_UNIT() NAMED_UNIT(*) )";
    EXPECT_REFUSED(box_file(odd, "#8 = LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(2.),#4);\n"), "a LENGTH_UNIT converted from #4");
    // A conversion that goes round in a circle.
    const std::string loop = "( CONVERSION_BASED_UNIT('LOOP',#8) LENGTH_UNIT() NAMED_UNIT(*) )";
    EXPECT_REFUSED(box_file(loop, "#8 = LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(2.),#3);\n"),
                   "more than 8 conversion-based units");
}

TEST(StepPart21, TheStructureIsWhole) {
    EXPECT_REFUSED(box_file(millimetre, "#9 = VECTOR('',#99,1.);\n"), "#99 is referred to but not defined");
    EXPECT_REFUSED(box_file(millimetre, "#2 = CARTESIAN_POINT('',(1.,1.,1.));\n"), "entity #2 is defined twice");
    EXPECT_REFUSED(box_file(millimetre, "#8 = ;ARTESIAN_POINT('',(1.,1.,1.));\n"), "an entity is NAME(...)");
    EXPECT_REFUSED(box_file(millimetre, "#8 = CARTESIAN_POINT('',(1.,1.,1.);\n"), "';' inside an open parameter list");
    EXPECT_REFUSED(box_file(millimetre, "#8 = CARTESIAN_POINT('' (1.,1.,1.));\n"), "expected ',' or ')'");
    EXPECT_REFUSED(box_file(millimetre, "#8 = CARTESIAN_POINT('',(1.,1.,1.));\n#4294967296 = FOO();\n"), "beyond 2147483647");
    EXPECT_REFUSED(box_file(millimetre, "#8 = CARTESIAN_POINT('\x01',(1.,1.,1.));\n#9 = FOO(\x01);\n"), "unexpected byte 0x01");
    EXPECT_REFUSED(box_file(millimetre, "/* never closed"), "comment '/*' is never closed");
    std::string cut = box_file(millimetre);
    cut.resize(cut.size() / 2);
    EXPECT_REFUSED(cut, "");
    StepBounds few;
    few.max_entities = 5;
    EXPECT_THROW(scan_step_part21(box_file(millimetre), "t.stp", few), ParseError);
    // The line named is the one that holds the fault.
    EXPECT_NE(refusal(box_file(millimetre, "#9 = VECTOR('',#99,1.);\n")).find("t.stp:15:"), std::string::npos);
}

// Every public file in ../shared/cad passes, with the length unit its README states (the
// Pro/ENGINEER file assigns inches to its geometry; its millimetres are those of a derived unit).
TEST(StepPart21, TheSharedFilesOfManyCadSystemsPass) {
    const std::filesystem::path shared = std::filesystem::path(ASMPLAN_SHARED_DIR) / "cad";
    if (!std::filesystem::is_directory(shared)) GTEST_SKIP() << shared << " is absent: the public STEP files are not shipped";
    const std::map<std::string, std::vector<double>> units{{"occt_trj5_s1-in-214.stp", {10.0}}, {"as1_pe_203.stp", {25.4}}};
    int read = 0;
    for (const auto& dir : {shared, shared / "real"}) {
        if (!std::filesystem::is_directory(dir)) continue;
        for (const auto& entry : std::filesystem::directory_iterator(dir)) {
            const std::string ext = entry.path().extension().string();
            if (ext != ".stp" && ext != ".step" && ext != ".STEP") continue;
            SCOPED_TRACE(entry.path().string());
            StepScan scan;
            EXPECT_NO_THROW(scan = scan_step_part21(read_text_file(entry.path().string()), entry.path().string()));
            EXPECT_GT(scan.entities, 1000u);
            EXPECT_GT(scan.extent_mm, 10.0);
            const auto expected = units.find(entry.path().filename().string());
            EXPECT_EQ(scan.length_units_mm, expected == units.end() ? std::vector<double>{1.0} : expected->second);
            ++read;
        }
    }
    EXPECT_GE(read, 1);
}

}  // namespace
}  // namespace asmplan
