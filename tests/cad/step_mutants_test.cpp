// SPDX-License-Identifier: Apache-2.0
// Hostile STEP files (issue 31, item 4): the project's own bracket assembly nested 200,000
// deep, byte-flipped at seeded random places, with a NaN coordinate, a part scaled by 1e12, and
// every unit case. Each is a clear error naming the file or a product that `check` reads, read
// within 10 s and 1 GiB (the reader's child-process limits, so a runaway could not pass
// silently), and none a crash of the caller.
#include <gtest/gtest.h>

#include <filesystem>
#include <algorithm>
#include <cctype>
#include <random>

#include <fmt/format.h>

#include "cad/bracket_example.hpp"
#include "io/product_json.hpp"
#include "planning/cad_import.hpp"
#include "util/errors.hpp"
#include "util/file.hpp"
#include "../support/binary_dir.hpp"
#include "../support/cli_run.hpp"

namespace asmplan {
namespace {

using testing::ScratchDir;

std::string bracket_text() { return read_text_file(testing::binary_dir() + "/examples/bracket_assembly.stp"); }

struct Verdict {
    bool refused = false;
    std::string message;
};

// Imports `text` as `name` within the issue's bounds; a product must read back as `check` reads it.
Verdict import_text(const ScratchDir& dir, const std::string& name, const std::string& text) {
    const std::string path = dir.write(name, text);
    CadImportRequest request;
    request.path = path;
    request.options.mesh.limits.seconds = 10;
    request.options.mesh.limits.memory_bytes = std::uint64_t{1} << 30;
    try {
        const CadImportOutcome out = import_cad_product(request);
        EXPECT_NO_THROW(parse_product(product_to_json(out.product).dump(), path)) << name;
        return {false, ""};
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path), std::string::npos) << "the error does not name the file: " << message;
        return {true, message};
    } catch (const NoPlan& e) {
        return {true, e.what()};
    }
}

std::string replaced(std::string text, const std::string& from, const std::string& to, bool all = false) {
    std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    while (at != std::string::npos) {
        text.replace(at, from.size(), to);
        if (!all) break;
        at = text.find(from, at + to.size());
    }
    return text;
}

TEST(StepMutants, NestedNanScaledAndUnitCasesAreClearErrors) {
    ScratchDir dir;
    const std::string text = bracket_text();
    ASSERT_FALSE(import_text(dir, "original.stp", text).refused);
    const std::string point = "#12 = CARTESIAN_POINT('',(0.,0.,0.));";
    const std::vector<std::tuple<std::string, std::string, std::string>> cases{
        {"nested.stp",
         replaced(text, point, "#12 = CARTESIAN_POINT(''," + std::string(200000, '(') + "0." + std::string(200000, ')') + ");"),
         "nested more than 64 deep"},
        {"nan.stp", replaced(text, point, "#12 = CARTESIAN_POINT('',(NAN,0.,0.));"), "is not a parameter"},
        {"overflow.stp", replaced(text, point, "#12 = CARTESIAN_POINT('',(1.E999,0.,0.));"), "beyond the range of a double"},
        {"scaled.stp", replaced(text, point, "#12 = CARTESIAN_POINT('',(1.E12,0.,0.));"), "larger than any a CAD model holds"},
        {"kilometre.stp", replaced(text, "SI_UNIT(.MILLI.,.METRE.)", "SI_UNIT(.KILO.,.METRE.)", true), "mm from the origin"},
        {"nanometre.stp", replaced(text, "SI_UNIT(.MILLI.,.METRE.)", "SI_UNIT(.NANO.,.METRE.)", true), "less than 0.01 mm"},
        // The base plate (its widest side in millimetres) read in metres: beyond the 100 m a part
        // may be, refused before meshing.
        {"metres.stp", replaced(text, "SI_UNIT(.MILLI.,.METRE.)", "SI_UNIT($,.METRE.)", true),
         fmt::format("is {:g} mm wide", 1000 * std::max(BracketExample{}.plate_length, BracketExample{}.plate_width))},
        {"prefix.stp", replaced(text, "SI_UNIT(.MILLI.,.METRE.)", "SI_UNIT(.MILLIONS.,.METRE.)"), "not an SI prefix"},
        {"seconds.stp", replaced(text, "SI_UNIT(.MILLI.,.METRE.)", "SI_UNIT($,.SECOND.)"), "a LENGTH_UNIT in .SECOND."},
    };
    for (const auto& [name, mutant, words] : cases) {
        const Verdict v = import_text(dir, name, mutant);
        EXPECT_TRUE(v.refused) << name;
        EXPECT_NE(v.message.find(words), std::string::npos) << name << ": " << v.message;
        const auto cli = testing::run({"import-cad", dir.path(name), "--out", dir.path("out.json")});
        EXPECT_EQ(cli.code, 2) << name << cli.err;
        EXPECT_FALSE(std::filesystem::exists(dir.path("out.json")));
    }
    // Conversion factors of zero and below: an inch that is no length.
    for (const std::string factor : {"0.", "-25.4"}) {
        std::string inch = replaced(text, "( LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.) )",
                                    "( CONVERSION_BASED_UNIT('INCH',#99990) LENGTH_UNIT() NAMED_UNIT(*) )");
        inch = replaced(inch, "ENDSEC;\nEND-ISO-10303-21;",
                        "#99990 = LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(" + factor +
                            "),#99991);\n#99991 = ( LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.) );\n"
                            "ENDSEC;\nEND-ISO-10303-21;");
        const Verdict v = import_text(dir, "factor.stp", inch);
        EXPECT_TRUE(v.refused) << factor;
        EXPECT_NE(v.message.find("the conversion factor " + std::string(factor == "0." ? "0" : "-25.4")), std::string::npos)
            << v.message;
    }
}

TEST(StepMutants, ByteFlipsAreEachAClearErrorOrAValidProduct) {
    ScratchDir dir;
    const std::string text = bracket_text();
    const std::size_t data = text.find("DATA;");
    ASSERT_NE(data, std::string::npos);
    const std::string likely = "0123456789#(),;.'E-=$*";
    int refused = 0, read = 0;
    for (unsigned seed = 1; seed <= 40; ++seed) {
        std::mt19937 random(seed);
        std::string mutant = text;
        // One to three bytes each, half of them from the syntax's own characters.
        const int flips = 1 + static_cast<int>(random() % 3);
        for (int f = 0; f < flips; ++f) {
            const std::size_t at = data + 5 + random() % (text.size() - data - 5);
            mutant[at] = random() % 2 ? likely[random() % likely.size()] : static_cast<char>(random() % 256);
        }
        const Verdict v = import_text(dir, "flipped" + std::to_string(seed) + ".stp", mutant);
        (v.refused ? refused : read) += 1;
    }
    // Each was decided one way or the other, the process still standing.
    EXPECT_EQ(refused + read, 40);
    EXPECT_GT(refused, 0);
}

// Mutants that keep the syntax whole and every reference defined, so that they pass the scan
// and reach OpenCASCADE: a reference swapped for another entity of another type (a point where
// an edge was), a digit of a number changed.
TEST(StepMutants, WellFormedMutantsThatReachOpenCascadeAreDecidedToo) {
    ScratchDir dir;
    const std::string text = bracket_text();
    const std::size_t data = text.find("DATA;");
    std::vector<std::size_t> references;  // where a '#' in a parameter list is
    for (std::size_t at = text.find('#', data); at != std::string::npos; at = text.find('#', at + 1))
        if (text[at - 1] == ',' || text[at - 1] == '(') references.push_back(at);
    int entities = 0;
    for (std::size_t at = text.find("\n#", data); at != std::string::npos; at = text.find("\n#", at + 1)) ++entities;
    int refused = 0, read = 0, faults = 0;
    for (unsigned seed = 1; seed <= 30; ++seed) {
        std::mt19937 random(seed);
        std::string mutant = text;
        std::vector<std::size_t> places;
        for (int f = 0; f < 3; ++f) places.push_back(references[random() % references.size()]);
        std::sort(places.rbegin(), places.rend());  // from the end, so that earlier places stay put
        for (const std::size_t at : places) {
            std::size_t end = at + 1;
            while (std::isdigit(static_cast<unsigned char>(mutant[end]))) ++end;
            mutant.replace(at, end - at, "#" + std::to_string(1 + random() % static_cast<unsigned>(entities)));
        }
        const Verdict v = import_text(dir, "swapped" + std::to_string(seed) + ".stp", mutant);
        (v.refused ? refused : read) += 1;
        if (v.message.find("OpenCASCADE's reader") != std::string::npos) ++faults;
    }
    EXPECT_EQ(refused + read, 30);
    // How many ended OpenCASCADE's reader by a fault (its child process, not this one).
    RecordProperty("faults_in_the_child", faults);
}

}  // namespace
}  // namespace asmplan
