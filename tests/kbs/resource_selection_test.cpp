// SPDX-License-Identifier: Apache-2.0
// The CLIPS rules of rules/resource-selection.clp: each rule fires just inside its bound and not
// just outside; the punching machine gets Lakshman and Yatindra 2017 Table 3; errors name file, line and part.
#include "kbs/resource_selection.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/cli.hpp"
#include "io/product_json.hpp"
#include "io/resource_json.hpp"
#include "kbs/clips_engine.hpp"
#include "solvers/registry.hpp"
#include "../support/paths.hpp"

namespace asmplan {
namespace {

Product one_part(PartType type, PartAttributes attributes) {
    Product p;
    p.name = "hand-made";
    p.source = "hand-made";
    Part part;
    part.id = 1;
    part.name = "probe";
    part.type = type;
    part.attributes = std::move(attributes);
    p.parts.push_back(part);
    p.precedence = {{0}};
    p.stability = {{0}};
    return p;
}

Resource gripper(int fingers, const std::string& tip, const std::string& shape, double opening, double force) {
    Resource r;
    r.name.assign(1, 'G');
    r.kind = ResourceKind::Gripper;
    r.fingers = fingers;
    r.tip_type = tip;
    r.shape = shape;
    r.max_opening = opening;
    r.gripping_force = force;
    return r;
}

Resource vacuum(const std::string& cup, const std::string& shape, double cup_diameter, double force) {
    Resource r;
    r.name.assign(1, 'V');
    r.kind = ResourceKind::Gripper;
    r.type = "vacuum";
    r.fingers = 0;
    r.tip_type = cup;
    r.shape = shape;
    r.cup_diameter = cup_diameter;
    r.gripping_force = force;
    return r;
}

Resource tool(std::string type, double size_1, double size_2 = 0) {
    Resource r;
    r.name.assign(1, 'T');
    r.kind = ResourceKind::Tool;
    r.type = std::move(type);
    r.size_1 = size_1;
    r.size_2 = size_2;
    return r;
}

// The rule that selected the single resource for the single part, or "" when none did.
std::string fired(const Product& p, const Resource& r, double mu = 0.3) {
    ResourceCatalogue c;
    c.source = "hand-made catalogue";
    c.resources.push_back(r);
    SelectionOptions o;
    o.mu = mu;
    const SelectionResult s = select_resources(p, c, o);
    return s.parts.front().candidates.empty() ? "" : s.parts.front().candidates.front().rule;
}

PartAttributes solid(const std::string& shape, double mass, double breadth, double diameter = 0) {
    PartAttributes a;
    a.shape = shape;
    a.mass = mass;
    a.breadth = breadth;
    if (diameter > 0) a.diameter = diameter;
    return a;
}

PartAttributes fastener(const std::string& type, const std::string& head, double head_1, double head_2 = 0, double diameter = 0) {
    PartAttributes a;
    a.fastener_type = type;
    a.head_type = head;
    a.head_size_1 = head_1;
    if (head_2 > 0) a.head_size_2 = head_2;
    if (diameter > 0) a.diameter = diameter;
    return a;
}

// m g / (2 mu) for 2 kg: 2 * 9.81 / 0.6 = 32.7 N.
constexpr double two_kg_force = 2 * 9.81 / 0.6;

TEST(ResourceRules, GripperSelection1TwoFingersCuboidal) {
    const Product part = one_part(PartType::Functional, solid("cuboidal", 2, 50));
    EXPECT_EQ(fired(part, gripper(2, "flat", "cuboidal", 50.5, 40)), "gripper_selection_1");
    EXPECT_EQ(fired(part, gripper(2, "flat", "cuboidal", 50, 40)), "");                      // opening = breadth
    EXPECT_EQ(fired(part, gripper(2, "flat", "cuboidal", 60, two_kg_force)), "gripper_selection_1");
    EXPECT_EQ(fired(part, gripper(2, "flat", "cuboidal", 60, two_kg_force - 0.01)), "");     // force just below
    EXPECT_EQ(fired(part, gripper(2, "flat", "cylindrical", 60, 40)), "");                   // made for another shape
    EXPECT_EQ(fired(part, gripper(2, "flat", "any", 60, 40)), "gripper_selection_1");
    // mu is a parameter: with mu = 0.6 half the force suffices.
    EXPECT_EQ(fired(part, gripper(2, "flat", "cuboidal", 60, two_kg_force / 2), 0.6), "gripper_selection_1");
    EXPECT_EQ(fired(part, gripper(2, "flat", "cuboidal", 60, two_kg_force / 2 - 0.01), 0.6), "");
}

TEST(ResourceRules, GripperSelection2ThreeFingersCuboidal) {
    const Product part = one_part(PartType::Functional, solid("cuboidal", 2, 50));
    EXPECT_EQ(fired(part, gripper(3, "flat", "cuboidal", 51, 40)), "gripper_selection_2");
    EXPECT_EQ(fired(part, gripper(3, "flat", "cuboidal", 50, 40)), "");
    EXPECT_EQ(fired(part, gripper(3, "flat", "cuboidal", 51, two_kg_force - 0.01)), "");
}

TEST(ResourceRules, RoundPartsAreHeldAcrossTheirDiameter) {
    const Product cylinder = one_part(PartType::Functional, solid("cylindrical", 2, 0, 20));
    EXPECT_EQ(fired(cylinder, gripper(3, "flat", "cylindrical", 20.1, 40)), "gripper_round_three_finger");
    EXPECT_EQ(fired(cylinder, gripper(3, "flat", "cylindrical", 20, 40)), "");
    EXPECT_EQ(fired(cylinder, gripper(2, "v_groove", "cylindrical", 21, 40)), "gripper_round_v_groove");
    EXPECT_EQ(fired(cylinder, gripper(2, "v_groove", "cylindrical", 20, 40)), "");
    EXPECT_EQ(fired(cylinder, gripper(2, "v_groove", "cylindrical", 21, two_kg_force - 0.01)), "");
    EXPECT_EQ(fired(cylinder, gripper(2, "flat", "cylindrical", 21, 40)), "");  // two flat fingers do not centre it
}

TEST(ResourceRules, FlatAndOtherPartsAreHeldAcrossTheirBreadth) {
    const Product plate = one_part(PartType::Functional, solid("flat", 2, 60));
    EXPECT_EQ(fired(plate, gripper(3, "adaptive", "flat", 61, 40)), "gripper_flat_or_other");
    EXPECT_EQ(fired(plate, gripper(3, "adaptive", "flat", 60, 40)), "");
    EXPECT_EQ(fired(plate, gripper(3, "adaptive", "flat", 61, two_kg_force - 0.01)), "");
}

// m g S for 2 kg with the default S = 2: 2 * 9.81 * 2 = 39.24 N.
constexpr double two_kg_suction = 2 * 9.81 * 2;

TEST(ResourceRules, SuctionCupsHoldFlatFacesAtLeastAsWideAsTheCup) {
    const Product plate = one_part(PartType::Functional, solid("flat", 2, 60));
    EXPECT_EQ(fired(plate, vacuum("suction_cup", "flat", 60, 40)), "gripper_vacuum_flat");        // cup = breadth
    EXPECT_EQ(fired(plate, vacuum("suction_cup", "flat", 60.01, 40)), "");                        // cup wider than the face
    EXPECT_EQ(fired(plate, vacuum("suction_cup", "flat", 40, two_kg_suction)), "gripper_vacuum_flat");
    EXPECT_EQ(fired(plate, vacuum("suction_cup", "flat", 40, two_kg_suction - 0.01)), "");        // force just below m g S
    EXPECT_EQ(fired(plate, vacuum("suction_cup", "any", 40, 40)), "gripper_vacuum_flat");
    EXPECT_EQ(fired(plate, vacuum("suction_cup", "spherical", 40, 40)), "");                      // made for another shape
    EXPECT_EQ(fired(plate, vacuum("bellows_cup", "any", 40, 40)), "");                            // a bellows cup is for balls
    // A cuboid's breadth is a flat face too.
    EXPECT_EQ(fired(one_part(PartType::Functional, solid("cuboidal", 2, 50)), vacuum("suction_cup", "any", 50, 40)),
              "gripper_vacuum_flat");
    // The safety factor is a parameter: with S = 1.5 less force suffices.
    ResourceCatalogue c;
    c.resources.push_back(vacuum("suction_cup", "flat", 40, 2 * 9.81 * 1.5));
    SelectionOptions o;
    EXPECT_TRUE(select_resources(plate, c, o).parts.front().candidates.empty());
    o.suction_safety = 1.5;
    EXPECT_EQ(select_resources(plate, c, o).parts.front().candidates.size(), 1u);
}

TEST(ResourceRules, BellowsCupsHoldBallsAtLeastAsWideAsTheCup) {
    const Product ball = one_part(PartType::Functional, solid("spherical", 2, 0, 50));
    EXPECT_EQ(fired(ball, vacuum("bellows_cup", "spherical", 50, 40)), "gripper_vacuum_spherical");
    EXPECT_EQ(fired(ball, vacuum("bellows_cup", "spherical", 50.01, 40)), "");
    EXPECT_EQ(fired(ball, vacuum("bellows_cup", "spherical", 30, two_kg_suction)), "gripper_vacuum_spherical");
    EXPECT_EQ(fired(ball, vacuum("bellows_cup", "spherical", 30, two_kg_suction - 0.01)), "");
    EXPECT_EQ(fired(ball, vacuum("suction_cup", "any", 30, 40)), "");  // a flat cup does not seal on a ball
    // Mechanical grippers for balls: three concentric fingers across the diameter.
    EXPECT_EQ(fired(ball, gripper(3, "flat", "spherical", 50.1, 40)), "gripper_round_three_finger");
    EXPECT_EQ(fired(ball, gripper(3, "flat", "spherical", 50, 40)), "");
}

TEST(ResourceRules, TheDefaultCatalogueHoldsBallsAndPlatesByVacuum) {
    const ResourceCatalogue catalogue = read_catalogue_file(std::string(ASMPLAN_DATA_DIR) + "/resources/catalogue.json");
    auto names = [&](const Product& p) {
        std::vector<std::string> out;
        const SelectionResult s = select_resources(p, catalogue);
        for (const auto& c : s.parts.front().candidates) out.push_back(c.resource);
        return out;
    };
    // A 1 kg ball of 70 mm: the bellows cup of 60 mm (169.6 N >= 19.62 N) and the 80 mm
    // concentric gripper (400 N >= 16.35 N), by preference.
    EXPECT_EQ(names(one_part(PartType::Functional, solid("spherical", 1, 0, 70))),
              (std::vector<std::string>{"bellows cup 60", "concentric 3-finger gripper 80"}));
    // A 5 kg ball: m g S = 98.1 N, within the bellows cup's 169.6 N; 9 kg (176.6 N) is not.
    EXPECT_EQ(names(one_part(PartType::Functional, solid("spherical", 9, 0, 70))),
              (std::vector<std::string>{"concentric 3-finger gripper 80"}));
    // A 3 kg sheet 200 mm wide: too wide for any finger gripper (155 mm at most); the 40 mm cup
    // holds 75.4 N >= 58.86 N.
    EXPECT_EQ(names(one_part(PartType::Functional, solid("flat", 3, 200))), (std::vector<std::string>{"suction cup 40"}));
}

TEST(ResourceRules, AttributeValuesOutsideTheRulesAreNamedWithTheAllowedList) {
    Product p = one_part(PartType::Functional, solid("sphere", 1, 0, 30));
    const auto issues = attribute_issues(p);
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_EQ(issues[0].field, "parts[0].attributes.shape");
    EXPECT_EQ(issues[0].message,
              "'sphere' is not one of the values the rules know: cuboidal, cylindrical, spherical, disc_shaped, flat, others");
    // Values are compared as the rules see them.
    p.parts[0].attributes.shape = "Disc-shaped";
    EXPECT_TRUE(attribute_issues(p).empty());
    const Product bolt = one_part(PartType::Fastener, fastener("stud", "hexagonal", 10));
    ASSERT_EQ(attribute_issues(bolt).size(), 1u);
    EXPECT_EQ(attribute_issues(bolt)[0].field, "parts[0].attributes.fastener_type");
    ResourceCatalogue c;
    c.source = "cat.json";
    c.resources.push_back(gripper(2, "magnetic", "cuboidal", 50, 40));
    const auto bad = catalogue_issues(c);
    ASSERT_EQ(bad.size(), 1u);
    EXPECT_EQ(bad[0].field, "resources[0].tip_type");
    // Selection refuses them with the same message, not CLIPS's own.
    try {
        select_resources(one_part(PartType::Functional, solid("sphere", 1, 0, 30)), c);
        ADD_FAILURE() << "no error";
    } catch (const ValidationError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("hand-made: error: parts[0].attributes.shape: 'sphere' is not one of"), std::string::npos) << what;
        EXPECT_NE(what.find("cat.json: error: resources[0].tip_type: 'magnetic' is not one of"), std::string::npos) << what;
    }
}

TEST(ResourceCatalogueFile, AGripperIsMechanicalWithFingersOrVacuumWithACup) {
    auto error = [](const std::string& entry) {
        try {
            parse_catalogue("{\"resources\": [" + entry + "]}", "cat.json");
        } catch (const ValidationError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(error(R"({"name": "cup", "kind": "gripper", "type": "vacuum", "tip_type": "suction_cup", "gripping_force": 50})"),
              "cat.json: resources[0].cup_diameter: a vacuum gripper needs its cup diameter in mm");
    EXPECT_EQ(error(R"({"name": "cup", "kind": "gripper", "type": "vacuum", "cup_diameter": 40, "gripping_force": 50})"),
              "cat.json: resources[0].tip_type: a vacuum gripper's tip_type is suction_cup (flat faces) or bellows_cup "
              "(spherical parts), got ''");
    EXPECT_EQ(error(R"({"name": "cup", "kind": "gripper", "type": "vacuum", "fingers": 2, "cup_diameter": 40, "tip_type": "suction_cup"})"),
              "cat.json: resources[0].fingers: a vacuum gripper has no fingers (leave it out, or 0)");
    EXPECT_EQ(error(R"({"name": "g", "kind": "gripper", "type": "parallel", "max_opening": 40, "gripping_force": 50})"),
              "cat.json: resources[0].fingers: a gripper needs its finger count (or \"type\": \"vacuum\" and a cup_diameter)");
    EXPECT_EQ(error(R"({"name": "g", "kind": "gripper", "type": "parallel", "fingers": 2, "tip_type": "suction_cup"})"),
              "cat.json: resources[0].tip_type: 'suction_cup' is a vacuum cup: give the gripper \"type\": \"vacuum\"");
    EXPECT_EQ(error(R"({"name": "cup", "kind": "gripper", "type": "vacuum", "cup_diameter": 40, "tip_type": "bellows_cup"})"), "");
}

TEST(ResourceRules, WrenchesForHexagonalBoltsAndNuts) {
    const Product bolt = one_part(PartType::Fastener, fastener("bolt", "hexagonal", 10));
    EXPECT_EQ(fired(bolt, tool("open_end_wrench", 10)), "tool_selection_7");
    EXPECT_EQ(fired(bolt, tool("open_end_wrench", 11)), "");  // one size off
    EXPECT_EQ(fired(bolt, tool("socket_wrench", 10)), "tool_selection_8");
    EXPECT_EQ(fired(bolt, tool("socket_wrench", 8)), "");
    EXPECT_EQ(fired(bolt, tool("adjustable_wrench", 6, 10)), "tool_selection_9");
    EXPECT_EQ(fired(bolt, tool("adjustable_wrench", 11, 24)), "");
    const Product nut = one_part(PartType::Fastener, fastener("nut", "hexagonal", 13));
    EXPECT_EQ(fired(nut, tool("open_end_wrench", 13)), "tool_selection_10");
    EXPECT_EQ(fired(nut, tool("open_end_wrench", 14)), "");
    EXPECT_EQ(fired(nut, tool("socket_wrench", 13)), "tool_nut_socket_wrench");
    EXPECT_EQ(fired(nut, tool("socket_wrench", 12)), "");
    EXPECT_EQ(fired(nut, tool("adjustable_wrench", 6, 13)), "tool_nut_adjustable_wrench");
    EXPECT_EQ(fired(nut, tool("adjustable_wrench", 6, 12)), "");
}

TEST(ResourceRules, ScrewDriversAllenKeysAndRivetGuns) {
    // The paper's slotted screw (0.6 / 0.4) and its two screw drivers (0.6 / 0.4 and 1.6 / 0.4).
    const Product slotted = one_part(PartType::Fastener, fastener("screw", "slotted", 0.6, 0.4));
    EXPECT_EQ(fired(slotted, tool("slotted_screw_driver", 0.6, 0.4)), "tool_screw_slotted");
    EXPECT_EQ(fired(slotted, tool("slotted_screw_driver", 1.6, 0.4)), "");
    const Product phillips = one_part(PartType::Fastener, fastener("screw", "phillips", 2));
    EXPECT_EQ(fired(phillips, tool("phillips_screw_driver", 2)), "tool_screw_phillips");
    EXPECT_EQ(fired(phillips, tool("phillips_screw_driver", 1)), "");
    const Product socket = one_part(PartType::Fastener, fastener("bolt", "hexagon_socket", 5));
    EXPECT_EQ(fired(socket, tool("allen_key", 5)), "tool_hexagon_socket");
    EXPECT_EQ(fired(socket, tool("allen_key", 4)), "");
    EXPECT_EQ(fired(socket, tool("open_end_wrench", 5)), "");  // a wrench does not drive a socket head
    const Product rivet = one_part(PartType::Fastener, fastener("rivet", "dome", 6.4, 0, 3.2));
    EXPECT_EQ(fired(rivet, tool("rivet_gun", 2.4, 3.2)), "tool_rivet_gun");
    EXPECT_EQ(fired(rivet, tool("rivet_gun", 4.0, 4.8)), "");
    EXPECT_EQ(fired(one_part(PartType::Fastener, fastener("rivet", "dome", 6.4, 0, 3.3)), tool("rivet_gun", 2.4, 3.2)), "");
}

TEST(ResourceRules, PunchingMachineReproducesTable3) {
    const Product product = read_product_file(testing::product_path("punching_machine"));
    // The paper's cell had no vacuum grippers: Table 3 is its selection without them. (With
    // them, the top cover, a light plate, may also take the 40 mm suction cup.)
    ResourceCatalogue catalogue = read_catalogue_file(std::string(ASMPLAN_DATA_DIR) + "/resources/catalogue.json");
    std::erase_if(catalogue.resources, [](const Resource& r) { return is_vacuum(r); });
    const SelectionResult s = select_resources(product, catalogue);
    // Lakshman and Yatindra 2017 Table 3, part by part.
    const std::vector<std::string> table3{
        "2-finger adaptive gripper", "3-finger adaptive gripper 1", "2-finger parallel gripper", "2-finger parallel gripper",
        "rivet gun 1", "rivet gun 1", "rivet gun 1", "rivet gun 1", "rivet gun 2", "rivet gun 2", "rivet gun 2",
        "rivet gun 2", "rivet gun 2", "rivet gun 2", "3-finger adaptive gripper 2", "3-finger adaptive gripper 2"};
    ASSERT_TRUE(s.all_assigned()) << s.unassigned_report();
    for (std::size_t k = 0; k < table3.size(); ++k) {
        ASSERT_EQ(s.parts[k].candidates.size(), 1u) << "part " << k + 1;
        EXPECT_EQ(s.parts[k].candidates.front().resource, table3[k]) << "part " << k + 1;
    }
    // The exact optimum with the selected tools equals the optimum with the paper's letters.
    Product selected = apply_selection(product, s);
    Product letters = product;
    const std::string abc = "ABCCDDDDEEEEEEFF";
    for (std::size_t k = 0; k < letters.parts.size(); ++k) letters.parts[k].tools = {std::string(1, abc[k])};
    const Problem a = compile_problem(selected), b = compile_problem(letters);
    const SolveResult ra = run_solver("exact", a, make_objective("lakshman", a), StopCondition{}, SolverOptions{});
    const SolveResult rb = run_solver("exact", b, make_objective("lakshman", b), StopCondition{}, SolverOptions{});
    EXPECT_EQ(ra.metrics.direction_changes + ra.metrics.tool_changes, 9);
    EXPECT_EQ(rb.metrics.direction_changes + rb.metrics.tool_changes, 9);
    EXPECT_EQ(ra.exact->optimal_sequences.to_string(), rb.exact->optimal_sequences.to_string());
}

TEST(ResourceRules, SeveralFittingResourcesAreAllKeptRankedByPreference) {
    const Product bolt = one_part(PartType::Fastener, fastener("bolt", "hexagonal", 13));
    const ResourceCatalogue catalogue = read_catalogue_file(std::string(ASMPLAN_DATA_DIR) + "/resources/catalogue.json");
    const SelectionResult s = select_resources(bolt, catalogue);
    std::vector<std::string> names;
    for (const auto& c : s.parts.front().candidates) names.push_back(c.resource);
    EXPECT_EQ(names, (std::vector<std::string>{"socket wrench 13", "open-end wrench 13", "adjustable wrench 6-24"}));
    // The optimisers then choose among them per step.
    EXPECT_EQ(apply_selection(bolt, s).parts.front().tools, names);
}

class SelectCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() / ("asmplan_select_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream((dir_ / name).string()) << text;
        return (dir_ / name).string();
    }
    int cli(const std::vector<std::string>& args, std::string& out, std::string& err) {
        std::ostringstream o, e;
        const int code = run_cli(args, o, e);
        out = o.str();
        err = e.str();
        return code;
    }
    std::filesystem::path dir_;
};

TEST_F(SelectCli, AMalformedRuleFileNamesFileAndLine) {
    const std::string rules = write("bad.clp",
                                    "; a comment\n(deftemplate MAIN::component (slot number))\n\n\n"
                                    "(defrule MAIN::broken (component (number ?n)) => (assert (x ?n))\n");
    std::string out, err;
    EXPECT_EQ(cli({"select-tools", testing::product_path("punching_machine"), "--rules", rules}, out, err), exit_bad_input);
    EXPECT_NE(err.find("bad.clp:5: '(' opened here is never closed"), std::string::npos) << err;
    const std::string rules2 = write("bad2.clp", "(deftemplate MAIN::component (slot number))\n(defrule r (component (colour ?c)) => (assert (x)))\n");
    EXPECT_EQ(cli({"select-tools", testing::product_path("punching_machine"), "--rules", rules2}, out, err), exit_bad_input);
    EXPECT_NE(err.find("bad2.clp:2: CLIPS refused (defrule r"), std::string::npos) << err;
    EXPECT_NE(err.find("colour"), std::string::npos) << err;
}

TEST_F(SelectCli, APartWithNoFittingResourceIsReportedWithTheFailedConditions) {
    Product p = read_product_file(testing::product_path("punching_machine"));
    p.parts[6].attributes.diameter = 6.0;  // rivet c: no gun takes 6 mm
    p.parts[14].attributes.diameter = 45;  // clip a: wider than gripper 2 opens
    const std::string path = (dir_ / "p.json").string();
    write_product_file(path, p);
    std::string out, err;
    EXPECT_EQ(cli({"select-tools", path}, out, err), exit_no_plan);
    EXPECT_NE(err.find("part 7 'Rivet c': no resource fits"), std::string::npos) << err;
    EXPECT_NE(err.find("rivet gun 2: shank diameter 6 mm is outside the nose range 4-4.8 mm"), std::string::npos) << err;
    EXPECT_NE(err.find("part 15 'Clip a': no resource fits"), std::string::npos) << err;
    EXPECT_NE(err.find("3-finger adaptive gripper 2: max opening 40 mm is not larger than the part's diameter 45 mm"),
              std::string::npos)
        << err;
    // Planning stops with the same message, unless told to go on.
    EXPECT_EQ(cli({"solve", path, "--select-tools"}, out, err), exit_no_plan);
    EXPECT_NE(err.find("part 7 'Rivet c'"), std::string::npos) << err;
    EXPECT_EQ(cli({"solve", path, "--select-tools", "--allow-unassigned"}, out, err), exit_ok) << err;
    EXPECT_EQ(cli({"select-tools", path, "--allow-unassigned"}, out, err), exit_ok);
}

TEST_F(SelectCli, WritesTheAssignmentBack) {
    Product p = read_product_file(testing::product_path("punching_machine"));
    for (auto& part : p.parts) part.tools.clear();
    const std::string in = (dir_ / "in.json").string(), outp = (dir_ / "out.json").string();
    write_product_file(in, p);
    std::string out, err;
    ASSERT_EQ(cli({"select-tools", in, "--write", outp}, out, err), exit_ok) << err;
    const Product written = read_product_file(outp);
    EXPECT_EQ(written.parts[0].tools, (std::vector<std::string>{"2-finger adaptive gripper"}));
    EXPECT_EQ(written.parts[15].tools, (std::vector<std::string>{"3-finger adaptive gripper 2"}));
    // And into a database.
    const std::string db = (dir_ / "p.db").string();
    ASSERT_EQ(cli({"db", "init", db}, out, err), exit_ok);
    ASSERT_EQ(cli({"db", "import", db, in}, out, err), exit_ok) << err;
    ASSERT_EQ(cli({"select-tools", "--db", db, "--product", "punching_machine", "--write-db"}, out, err), exit_ok) << err;
    ASSERT_EQ(cli({"solve", "--db", db, "--product", "punching_machine", "--json"}, out, err), exit_ok) << err;
    const auto j = nlohmann::json::parse(out);
    EXPECT_EQ(j["metrics"]["direction_changes"].get<int>() + j["metrics"]["tool_changes"].get<int>(), 9);
}

TEST(ClipsEngine, QuotesAndReadsFactsBack) {
    ClipsEngine e;
    e.load_text("(deftemplate t (slot s (type STRING)) (multislot m))", "inline");
    e.reset();
    e.assert_fact("(t (s " + ClipsEngine::quote("a \"quoted\" \\ name") + ") (m 1 2.5 x))");
    const auto facts = e.facts("t", {"s", "m"});
    ASSERT_EQ(facts.size(), 1u);
    EXPECT_EQ(facts[0].at("s").text, "a \"quoted\" \\ name");
    ASSERT_EQ(facts[0].at("m").items.size(), 3u);
    EXPECT_EQ(facts[0].at("m").items[1].number, 2.5);
    EXPECT_THROW(e.assert_fact("(t (nosuch 1))"), RuleError);
    EXPECT_THROW(e.facts("nosuch", {}), RuleError);
}

}  // namespace
}  // namespace asmplan
