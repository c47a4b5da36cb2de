// SPDX-License-Identifier: Apache-2.0
// Issue 29, item 8: rack slots laid out for the product, and a STEP file that plans without a
// cell of its own in asmplan's generic cell, said so.
#include "taskplan/rack_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/workcell_json.hpp"
#include "util/errors.hpp"
#include "../support/cli_run.hpp"

namespace asmplan {
namespace {

Product sized_parts(const std::vector<double>& sizes) {
    Product p;
    p.name = "sized";
    for (std::size_t k = 0; k < sizes.size(); ++k) {
        Part part;
        part.id = static_cast<int>(k) + 1;
        part.name = "p" + std::to_string(k + 1);
        part.attributes.length = sizes[k];
        part.attributes.breadth = sizes[k] / 2;
        part.attributes.height = sizes[k] / 4;
        p.parts.push_back(part);
    }
    return p;
}

Workcell cell_with_area(double width, double depth) {
    Workcell c;
    c.source = "cell.json";
    c.rack_area = RackArea{{-100, 300, 20}, width, depth, 10};
    return c;
}

TEST(RackLayout, EveryPartGetsASlotOfItsSizeInsideTheAreaAndNoTwoOverlap) {
    const std::vector<double> sizes{30, 120, 45, 45, 80, 10, 200, 60};
    const Product product = sized_parts(sizes);
    const Workcell cell = with_rack_laid_out(cell_with_area(400, 400), product);
    ASSERT_EQ(cell.rack.size(), sizes.size());
    for (const Part& a : product.parts) {
        const Pose& p = cell.rack.at(a.id);
        const double half = (*a.attributes.length + 10) / 2;
        // Inside the area, the grasp point half the part's largest dimension above the table,
        // the tool pointing down.
        EXPECT_GE(p.x - half, -100 - 1e-9);
        EXPECT_LE(p.x + half, 300 + 1e-9);
        EXPECT_GE(p.y - half, 300 - 1e-9);
        EXPECT_LE(p.y + half, 700 + 1e-9);
        EXPECT_DOUBLE_EQ(p.z, 20 + *a.attributes.length / 2);
        EXPECT_EQ(p.rx, 180);
        for (const Part& b : product.parts) {
            if (b.id <= a.id) continue;
            const Pose& q = cell.rack.at(b.id);
            const double reach = half + (*b.attributes.length + 10) / 2;
            EXPECT_TRUE(std::abs(p.x - q.x) >= reach - 1e-9 || std::abs(p.y - q.y) >= reach - 1e-9)
                << "slots of parts " << a.id << " and " << b.id << " overlap";
        }
    }
    // First fit decreasing: the 200 mm part opens the first row at the corner.
    EXPECT_DOUBLE_EQ(cell.rack.at(7).x, -100 + 105);
    EXPECT_DOUBLE_EQ(cell.rack.at(7).y, 300 + 105);
}

TEST(RackLayout, ACellsOwnSlotsStayAndWhatDoesNotFitIsRefusedByName) {
    Workcell cell = cell_with_area(400, 100);
    cell.rack[2] = {0, 0, 0, 180, 0, 0};
    const Workcell laid = with_rack_laid_out(cell, sized_parts({50, 500, 50}));
    EXPECT_EQ(laid.rack.at(2).x, 0);  // the 500 mm part keeps the slot the cell gives it
    EXPECT_EQ(laid.rack.size(), 3u);
    try {
        with_rack_laid_out(cell_with_area(400, 100), sized_parts({50, 90, 95}));
        FAIL() << "three rows of 100 mm and more fitted into 100 mm";
    } catch (const ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("cell.json: rack_area: the parts do not fit its 400 x 100 mm"), std::string::npos)
            << e.what();
    }
    Product unsized = sized_parts({50});
    unsized.parts[0].attributes = {};
    EXPECT_THROW(with_rack_laid_out(cell_with_area(400, 400), unsized), ValidationError);
    Workcell without;
    EXPECT_TRUE(with_rack_laid_out(without, unsized).rack.empty());
}

TEST(RackLayout, TheRackAreaIsReadAndWrittenAndItsFieldsChecked) {
    const std::string text = R"({"format": "asmplan-workcell", "version": 1,
        "rack_area": {"corner": [-400, 300, 0], "width_mm": 800, "depth_mm": 350, "gap_mm": 15}})";
    const Workcell c = parse_workcell(text, "area.json");
    ASSERT_TRUE(c.rack_area.has_value());
    EXPECT_EQ(c.rack_area->corner[1], 300);
    EXPECT_EQ(c.rack_area->gap_mm, 15);
    const Workcell again = parse_workcell(workcell_to_json(c).dump(), "again.json");
    EXPECT_EQ(again.rack_area->width_mm, 800);
    EXPECT_THROW(parse_workcell(R"({"rack_area": {"corner": [0, 0], "width_mm": 1, "depth_mm": 1}})", "x.json"), ValidationError);
    EXPECT_THROW(parse_workcell(R"({"rack_area": {"corner": [0, 0, 0], "width_mm": -1, "depth_mm": 1}})", "x.json"),
                 ValidationError);
    EXPECT_THROW(parse_workcell(R"({"rack_area": {"corner": [0, 0, 0], "width_mm": 1, "depth_mm": 1, "pitch": 3}})", "x.json"),
                 ValidationError);
}

}  // namespace
}  // namespace asmplan
