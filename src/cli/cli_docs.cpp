// SPDX-License-Identifier: Apache-2.0
#include "cli/cli_docs.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <sstream>

#include "cli/cli.hpp"
#include "cli/common.hpp"

namespace asmplan {

namespace {

struct Definition {
    std::ostringstream out, err;
    cli::CommandTable table;
    cli::Context context{out, err};
    CLI::App app{"asmplan: robotic assembly planning — tools, sequences, robot programs"};
    Definition() { build_cli(app, table, context); }
};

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
    if (o->get_items_expected_max() > 0 && !o->get_positional()) names += " " + (o->get_type_name().empty() ? "VALUE" : o->get_type_name());
    return names;
}

void man_options(const CLI::App& app, std::string& out) {
    for (const CLI::Option* o : app.get_options()) {
        if (o->get_positional()) {
            out += fmt::format(".TP\n.I {}\n{}\n", roff(o->get_name(true)), roff(o->get_description()));
            continue;
        }
        out += fmt::format(".TP\n.B {}\n{}\n", roff(option_names(o)), roff(o->get_description()));
    }
}

void man_subcommands(const CLI::App& app, const std::string& prefix, std::string& out) {
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
        const std::string name = prefix + sub->get_name();
        out += fmt::format(".SS {}\n{}\n", roff(name), roff(sub->get_description()));
        man_options(*sub, out);
        const std::string footer = sub->get_footer();
        if (!footer.empty()) out += fmt::format(".PP\n{}\n", roff(footer));
        man_subcommands(*sub, name + " ", out);
    }
}

std::string words(const CLI::App& app) {
    std::string w;
    for (const CLI::Option* o : app.get_options()) {
        if (o->get_positional()) continue;
        for (const auto& s : o->get_snames()) w += " -" + s;
        for (const auto& l : o->get_lnames()) w += " --" + l;
    }
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) w += " " + sub->get_name();
    return w.empty() ? w : w.substr(1);
}

void completion_cases(const CLI::App& app, const std::string& path, std::string& out) {
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
        const std::string key = path.empty() ? sub->get_name() : path + " " + sub->get_name();
        out += fmt::format("        \"{}\") words=\"{}\" ;;\n", key, words(*sub));
        completion_cases(*sub, key, out);
    }
}

}  // namespace

std::string man_page() {
    Definition d;
    std::string out = fmt::format(".TH ASMPLAN 1 \"\" \"asmplan {}\" \"User Commands\"\n", ASMPLAN_VERSION);
    out += ".SH NAME\nasmplan \\- robotic assembly planning: tools, sequences, robot programs\n";
    out += ".SH SYNOPSIS\n.B asmplan\n[\\fIOPTIONS\\fR] \\fISUBCOMMAND\\fR [\\fIARGS\\fR]\n";
    out += ".SH DESCRIPTION\nasmplan picks a gripper or tool for every part of a product, finds the feasible assembly "
           "sequence with the fewest tool and direction changes, plans the robot tasks and writes the robot program "
           "with its cycle time.\n";
    out += ".SH OPTIONS\n";
    man_options(d.app, out);
    out += ".SH SUBCOMMANDS\n";
    man_subcommands(d.app, "", out);
    out += ".SH EXIT STATUS\n0 ok, 1 no feasible plan, 2 bad input or usage.\n";
    out += ".SH FILES\nThe rules and bundled data are found in $ASMPLAN_RULES_DIR and $ASMPLAN_DATA_DIR, else in "
           "share/asmplan beside the program's prefix.\n";
    return out;
}

std::string bash_completion() {
    Definition d;
    std::string cases;
    completion_cases(d.app, "", cases);
    return fmt::format(R"(# bash completion for asmplan, written from its command-line definition.
_asmplan() {{
    local cur path="" word words i
    cur="${{COMP_WORDS[COMP_CWORD]}}"
    # The subcommand path typed so far: the words that name subcommands.
    for ((i = 1; i < COMP_CWORD; i++)); do
        word="${{COMP_WORDS[i]}}"
        case "${{path:+$path }}$word" in
{}        esac
    done
    case "$path" in
        "") words="{}" ;;
{}    esac
    if [[ "$cur" == -* || -n "$words" ]]; then
        COMPREPLY=($(compgen -W "$words" -- "$cur"))
    fi
    [[ ${{#COMPREPLY[@]}} -eq 0 ]] && COMPREPLY=($(compgen -f -- "$cur"))
}}
complete -F _asmplan asmplan
)",
                       [&] {
                           std::string known;
                           std::function<void(const CLI::App&, const std::string&)> walk = [&](const CLI::App& app, const std::string& p) {
                               for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
                                   const std::string key = p.empty() ? sub->get_name() : p + " " + sub->get_name();
                                   known += fmt::format("            \"{}\") path=\"{}\" ;;\n", key, key);
                                   walk(*sub, key);
                               }
                           };
                           walk(d.app, "");
                           return known;
                       }(),
                       words(d.app), cases);
}

}  // namespace asmplan
