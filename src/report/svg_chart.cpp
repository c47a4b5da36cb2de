// SPDX-License-Identifier: Apache-2.0
#include "report/svg_chart.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <string_view>

#include "report/precedence_graph.hpp"

namespace asmplan {

std::vector<double> nice_ticks(double low, double high, int count) {
    if (!(high > low)) high = low + 1;
    const double raw = (high - low) / std::max(1, count);
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    double step = power;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * power >= raw) {
            step = m * power;
            break;
        }
    std::vector<double> out;
    for (double v = std::ceil(low / step - 1e-9) * step; v <= high + step * 1e-9; v += step) out.push_back(std::abs(v) < step * 1e-9 ? 0 : v);
    return out;
}

std::vector<double> decade_ticks(double high) {
    std::vector<double> out;
    for (double v = 1; v <= std::max(1.0, high) * (1 + 1e-9); v *= 10) out.push_back(v);
    return out;
}

std::string tick_label(double v) {
    if (std::abs(v - std::round(v)) < 1e-9 && std::abs(v) < 1e15) return fmt::format("{:.0f}", v);
    return fmt::format("{:.4g}", v);
}

std::string csv_text(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
    auto field = [](const std::string& text) {
        // A spreadsheet runs a cell that starts with = + - @ (or a tab or return before one) as a
        // formula: such a cell is written with a leading apostrophe, unless it is a number.
        std::string s = text;
        if (!s.empty() && std::string_view("=+-@\t\r").find(s.front()) != std::string_view::npos) {
            char* end = nullptr;
            const double number = std::strtod(s.c_str(), &end);
            const bool numeric = end == s.c_str() + s.size() && std::isfinite(number);
            if (!numeric) s = "'" + s;
        }
        if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
        std::string q = "\"";
        for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
        return q + "\"";
    };
    std::string out;
    auto line = [&](const std::vector<std::string>& cells) {
        for (std::size_t k = 0; k < cells.size(); ++k) out += (k ? "," : "") + field(cells[k]);
        out += "\r\n";
    };
    line(header);
    for (const auto& r : rows) line(r);
    return out;
}

std::string csv_download(const std::string& name, const std::string& text, const std::string& label) {
    // Percent-encoding leaves only [A-Za-z0-9-._~%] in the attribute: nothing to escape there.
    std::string uri = "data:text/csv;charset=utf-8,";
    for (unsigned char c : text) {
        if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') uri += static_cast<char>(c);
        else uri += fmt::format("%{:02X}", c);
    }
    return fmt::format("<a class=\"export csv\" download=\"{}\" href=\"{}\">{}</a>", xml_escape(name), uri, xml_escape(label));
}

std::string svg_download(const std::string& svg_id, const std::string& name) {
    return fmt::format("<button type=\"button\" class=\"export svg-download\" data-target=\"{}\" data-file=\"{}\">SVG</button>",
                       xml_escape(svg_id), xml_escape(name));
}

std::string export_script() {
    return "<script>\n"
           "document.querySelectorAll('button.svg-download').forEach(function (button) {\n"
           "  button.addEventListener('click', function () {\n"
           "    var svg = document.getElementById(button.dataset.target);\n"
           "    var text = '<?xml version=\"1.0\" encoding=\"UTF-8\"?>\\n' + new XMLSerializer().serializeToString(svg);\n"
           "    var link = document.createElement('a');\n"
           "    link.href = URL.createObjectURL(new Blob([text], {type: 'image/svg+xml'}));\n"
           "    link.download = button.dataset.file;\n"
           "    document.body.appendChild(link);\n"
           "    link.click();\n"
           "    link.remove();\n"
           "    setTimeout(function () { URL.revokeObjectURL(link.href); }, 1000);\n"
           "  });\n"
           "});\n"
           "</script>\n";
}

std::string shortened(const std::string& text, std::size_t max) {
    if (text.size() <= max) return text;
    // The ellipsis goes in the middle: a name's start and its end (an instance number, a
    // size) both stay. Neither cut falls inside a UTF-8 character.
    const std::size_t keep = max > 1 ? max - 1 : 0;
    std::size_t head = (keep + 1) / 2, tail = text.size() - (keep - head);
    auto continuation = [&](std::size_t at) { return at < text.size() && (static_cast<unsigned char>(text[at]) & 0xC0) == 0x80; };
    while (head > 0 && continuation(head)) --head;
    while (continuation(tail)) ++tail;
    return text.substr(0, head) + "…" + text.substr(tail);
}

std::string part_label(const std::string& name, std::size_t max) {
    std::vector<std::string> path;
    for (std::size_t at = 0;;) {
        const std::size_t slash = name.find('/', at);
        path.push_back(name.substr(at, slash - at));
        if (slash == std::string::npos) break;
        at = slash + 1;
    }
    std::vector<std::string> parts;  // leaf first, then the assemblies that hold it, innermost first
    for (auto it = path.rbegin(); it != path.rend(); ++it)
        if (!it->empty()) parts.push_back(*it);
    if (parts.empty()) return shortened(name, max);
    const std::string separator = " · ";
    auto joined = [&] {
        std::string label;
        for (const auto& p : parts) label += (label.empty() ? "" : separator) + p;
        return label;
    };
    std::string label = joined();
    if (label.size() <= max || parts.size() == 1) return shortened(label, max);
    // Too long: each holder is cut in the middle to its share, so that its instance number (at
    // its end) still tells it from its siblings; if the shares are too small, the whole label is.
    const std::size_t holders = parts.size() - 1;
    const std::size_t fixed = parts.front().size() + holders * separator.size();
    const std::size_t share = fixed < max ? (max - fixed) / holders : 0;
    if (share < 4) return shortened(label, max);
    for (std::size_t k = 1; k < parts.size(); ++k) parts[k] = shortened(parts[k], share);
    return joined();
}

}  // namespace asmplan
