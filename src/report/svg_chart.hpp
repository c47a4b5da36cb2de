// SPDX-License-Identifier: Apache-2.0
// What every chart of the report shares: axis ticks at round numbers, the CSV and SVG export
// controls, and escaping. Charts are plain SVG with presentation attributes, so a downloaded
// chart looks as it does in the page.
#pragma once

#include <string>
#include <vector>

namespace asmplan {

// About `count` ticks at 1, 2 or 5 times a power of ten covering [low, high].
std::vector<double> nice_ticks(double low, double high, int count = 6);
// Powers of ten from 1 to at least `high` (a log axis).
std::vector<double> decade_ticks(double high);
// A tick label: integers without decimals, others with at most 4 significant digits.
std::string tick_label(double value);

// RFC 4180 CSV of a header and rows, every cell safe to open in a spreadsheet (a cell that would
// start a formula, =, +, -, @, gets a leading apostrophe unless it is a number).
std::string csv_text(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
// A link that downloads `text` as the file `name` (a data: URI; no script, works offline).
std::string csv_download(const std::string& name, const std::string& text, const std::string& label = "CSV");
// A button that downloads the SVG element with id `svg_id` as `name` (the page's small script).
std::string svg_download(const std::string& svg_id, const std::string& name);
// The script behind svg_download buttons.
std::string export_script();

// Shortens text to at most `max` bytes (and an ellipsis), cut in the middle.
std::string shortened(const std::string& text, std::size_t max);

// A part's name as a chart labels it: a CAD instance path ("nut-bolt-assembly_2/nut_3") is read
// leaf first ("nut_3 · nut-bolt-assembly_2"), so the part and its instance come before the
// assemblies that hold it; a label too long has each holder cut in the middle, keeping the
// instance number at its end ("bolt_1 · nu…1 · l-…1"). About `max` bytes (each cut adds an ellipsis).
std::string part_label(const std::string& name, std::size_t max);

}  // namespace asmplan
