// SPDX-License-Identifier: Apache-2.0
#include "cli/cli_docs.hpp"

#include <fmt/format.h>

#include "cli/cli_definition.hpp"
#include "util/version.hpp"

namespace asmplan {

using cli::Definition;

namespace {

// roff needs backslashes doubled and a leading dot or quote escaped.
std::string roff(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '\\') out += "\\e";
        else if (c == '-') out += "\\-";
        else out += c;
    }
    if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out = "\\&" + out;
    return out;
}

std::string option_names(const CLI::Option* o) {
    std::string names;
    for (const auto& s : o->get_snames()) names += (names.empty() ? "-" : ", -") + s;
    for (const auto& l : o->get_lnames()) names += (names.empty() ? "--" : ", --") + l;
    if (o->get_items_expected_max() > 0 && !o->get_positional()) names += " " + cli::plain_type_name(o);
    return names;
}

std::string option_description(const CLI::Option* o) {
    std::string range;
    cli::plain_type_name(o, &range);
    return range.empty() ? o->get_description() : fmt::format("{} (from {})", o->get_description(), range);
}

void man_options(const CLI::App& app, std::string& out) {
    for (const CLI::Option* o : app.get_options()) {
        if (o->get_positional()) {
            out += fmt::format(".TP\n.I {}\n{}\n", roff(o->get_name(true)), roff(o->get_description()));
            continue;
        }
        out += fmt::format(".TP\n.B {}\n{}\n", roff(option_names(o)), roff(option_description(o)));
    }
}

void man_subcommands(const CLI::App& app, const std::string& prefix, std::string& out) {
    for (const CLI::App* sub : cli::subcommands_of(app)) {
        const std::string name = prefix + sub->get_name();
        out += fmt::format(".SS {}\n{}\n", roff(name), roff(sub->get_description()));
        man_options(*sub, out);
        const std::string footer = sub->get_footer();
        if (!footer.empty()) out += fmt::format(".PP\n{}\n", roff(footer));
        man_subcommands(*sub, name + " ", out);
    }
}

// One example: what it does, then the command line.
void example(std::string& out, const std::string& what, const std::string& command) {
    out += fmt::format(".TP\n{}\n.B {}\n", roff(what), roff(command));
}

}  // namespace

std::string man_page() {
    Definition d;
    std::string out = fmt::format(".TH ASMPLAN 1 \"\" \"asmplan {}\" \"User Commands\"\n", asmplan_version());
    out += ".SH NAME\nasmplan \\- robotic assembly planning: tools, sequences, robot programs\n";
    out += ".SH SYNOPSIS\n.B asmplan\n[\\fIOPTIONS\\fR] \\fISUBCOMMAND\\fR [\\fIARGS\\fR]\n";
    out +=
        ".SH DESCRIPTION\nasmplan picks a gripper or tool for every part of a product, finds the feasible assembly "
        "sequence with the fewest tool and direction changes, plans the robot tasks and writes the robot program "
        "with its cycle time. A PRODUCT is a product JSON file, a STEP assembly, a TSPLIB sequential ordering "
        "file, or the name of a bundled case study (punching_machine, motor_drive, ...).\n";
    out += ".SH OPTIONS\n";
    man_options(d.app, out);
    out += ".SH SUBCOMMANDS\n";
    man_subcommands(d.app, "", out);
    out += ".SH EXAMPLES\n";
    example(out, "Choose the tools, find the best sequence and write the robot program of a bundled product:",
            "asmplan plan punching_machine --select-tools --out demo");
    example(out, "Decide whether a product can be assembled at all:", "asmplan check motor_drive");
    example(out, "The proven optimum and the number of optimal sequences:",
            "asmplan solve punching_machine --algo exact --objective lakshman --list 5");
    example(out, "Thirty seeded runs of three metaheuristics, as the papers compare them:",
            "asmplan compare punching_machine --algos cs,ihs,ga --runs 30 --threads 2");
    example(out, "A plan for a CAD assembly, and its report with the assembly in 3D:",
            "asmplan plan bracket_assembly.stp --out plan && asmplan report bracket_assembly.stp --out report.html");
    example(out, "A product database, and a solve saved in it:",
            "asmplan db init plant.db && asmplan db import plant.db motor_drive.json --add-tools && "
            "asmplan solve --db plant.db --product motor_drive --save");
    out += ".SH ENVIRONMENT\n";
    out +=
        ".TP\n.B ASMPLAN_RULES_DIR\nthe folder of the CLIPS rules (resource-selection.clp, task-planning.clp); by default "
        "share/asmplan/rules beside the program's prefix, or the source tree's rules/.\n";
    out +=
        ".TP\n.B ASMPLAN_DATA_DIR\nthe folder of the bundled data (products, robots, workcells, resources, references); "
        "by default share/asmplan/data beside the program's prefix, or the source tree's data/.\n";
    out +=
        ".TP\n.B ASMPLAN_THREE_JS\nthe three.js file the report's 3D view embeds (default "
        "/usr/share/javascript/three/three.min.js).\n";
    out +=
        ".TP\n.B SOURCE_DATE_EPOCH\nseconds since 1970: the date a report's footer gives instead of now, so that the same "
        "input makes the same file (reproducible-builds.org).\n";
    out += ".TP\n.B PATH\nwhere Graphviz's dot is looked for (graph \\-\\-layout auto or graphviz).\n";
    out += ".SH EXIT STATUS\n";
    out += ".TP\n.B 0\nsuccess.\n";
    out +=
        ".TP\n.B 1\nno feasible plan: the product cannot be assembled (parts that block each other, a precedence cycle), "
        "no resource fits a part, or an evaluated sequence is infeasible; the message says why.\n";
    out += ".TP\n.B 2\nbad input or usage: the message names the file, the field and what is wrong.\n";
    out += ".TP\n.B 130\nstopped by Ctrl-C during a search; the best found so far was printed.\n";
    out += ".SH FILES\n";
    out += ".TP\n.I share/asmplan/data/products/*.json\nthe bundled case studies, named by their names.\n";
    out += ".TP\n.I share/asmplan/examples/bracket_assembly.stp\nthe project's own STEP example.\n";
    out += ".SH SEE ALSO\n";
    out += ".BR dot (1),\n.BR sqlite3 (1),\n.BR chromium (1).\n";
    out +=
        "The documentation in the source's docs/: product-format.md, solvers.md, "
        "objectives.md, cad-import.md, robot-programs.md, workcell.md, report.md, serve.md, python.md, json-output.md.\n";
    return out;
}

}  // namespace asmplan
