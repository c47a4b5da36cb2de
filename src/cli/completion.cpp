// SPDX-License-Identifier: Apache-2.0
// The bash, zsh and fish completions of asmplan, from its command-line definition: every
// subcommand path with its options and subcommands, the values of the options that name a
// registry entry (algorithms, objectives, dialects, criteria, bundled products), and files
// elsewhere. The three scripts share one model of the command line (Model below).
#include <fmt/format.h>

#include <map>
#include <set>

#include "cli/cli_definition.hpp"
#include "cli/cli_docs.hpp"
#include "planning/listings.hpp"

namespace asmplan {

namespace {

struct OptionModel {
    std::vector<std::string> names;  // "--algo", "-a"
    std::string description;
    bool takes_value = false;
    const OptionChoices* choices = nullptr;
};

struct CommandModel {
    std::string path;  // "" for the top level, "solve", "db import"
    std::string description;
    std::vector<OptionModel> options;
    std::vector<std::string> subcommands;
    bool takes_product = false;  // a PRODUCT positional: bundled names besides files
};

// Lists that are comma-separated on the command line.
bool comma_list(const OptionChoices& c) {
    return std::find(c.options.begin(), c.options.end(), "algos") != c.options.end() ||
           std::find(c.options.begin(), c.options.end(), "pareto") != c.options.end();
}

struct Model {
    std::vector<OptionChoices> choices = option_choices();
    std::vector<CommandModel> commands;

    const OptionChoices* choices_of(const CLI::Option* o) const {
        for (const auto& c : choices)
            for (const auto& name : o->get_lnames())
                if (std::find(c.options.begin(), c.options.end(), name) != c.options.end()) return &c;
        return nullptr;
    }
    const OptionChoices* products() const {
        for (const auto& c : choices)
            if (std::find(c.options.begin(), c.options.end(), "product") != c.options.end()) return &c;
        return nullptr;
    }

    void add(const CLI::App& app, const std::string& path) {
        CommandModel command{path, app.get_description(), {}, {}, false};
        for (const CLI::Option* o : app.get_options()) {
            if (o->get_positional()) {
                if (o->get_name(true) == "PRODUCT") command.takes_product = true;
                continue;
            }
            OptionModel option{{}, o->get_description(), o->get_items_expected_max() > 0, choices_of(o)};
            for (const auto& l : o->get_lnames()) option.names.push_back("--" + l);
            for (const auto& s : o->get_snames()) option.names.push_back("-" + s);
            command.options.push_back(option);
        }
        for (const CLI::App* sub : cli::subcommands_of(app)) command.subcommands.push_back(sub->get_name());
        commands.push_back(command);
        for (const CLI::App* sub : cli::subcommands_of(app))
            add(*sub, path.empty() ? sub->get_name() : path + " " + sub->get_name());
    }

    Model() {
        const cli::Definition d;
        add(d.app, "");
    }

    // Every option name that takes values of one list, over all subcommands ("--algo|-a").
    std::map<const OptionChoices*, std::set<std::string>> names_by_choices() const {
        std::map<const OptionChoices*, std::set<std::string>> out;
        for (const auto& command : commands)
            for (const auto& option : command.options)
                if (option.choices) out[option.choices].insert(option.names.begin(), option.names.end());
        return out;
    }
};

std::string joined(const std::vector<std::string>& words, const std::string& separator = " ") {
    std::string out;
    for (const auto& w : words) out += (out.empty() ? "" : separator) + w;
    return out;
}

std::string words_of(const CommandModel& c) {
    std::vector<std::string> words;
    for (const auto& o : c.options) words.insert(words.end(), o.names.begin(), o.names.end());
    words.insert(words.end(), c.subcommands.begin(), c.subcommands.end());
    return joined(words);
}

std::string alternatives(const std::set<std::string>& names) { return joined({names.begin(), names.end()}, "|"); }

// A string inside fish's single quotes.
std::string fish_quoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) {
        if (c == '\'' || c == '\\') out += '\\';
        out += c;
    }
    return out + "'";
}

}  // namespace

std::string bash_completion() {
    const Model model;
    std::string paths, words, values, products;
    for (const auto& c : model.commands) {
        if (!c.path.empty()) paths += fmt::format("            \"{}\") path=\"{}\" ;;\n", c.path, c.path);
        words += fmt::format("        \"{}\") words=\"{}\"{} ;;\n", c.path, words_of(c), c.takes_product ? "; product=1" : "");
    }
    for (const auto& [choices, names] : model.names_by_choices()) {
        const std::string list = joined(choices->values);
        if (comma_list(*choices))
            values += fmt::format("        {}) __asmplan_list \"{}\"; return ;;\n", alternatives(names), list);
        else
            values +=
                fmt::format("        {}) COMPREPLY=($(compgen -W \"{}\" -- \"$cur\")); return ;;\n", alternatives(names), list);
    }
    if (const OptionChoices* p = model.products()) products = joined(p->values);
    return fmt::format(R"(# bash completion for asmplan, written from its command-line definition.
# The last word of a comma-separated list (--algos ga,cs,...).
__asmplan_list() {{
    local head=""
    [[ "$cur" == *,* ]] && head="${{cur%,*}},"
    COMPREPLY=($(compgen -P "$head" -W "$1" -- "${{cur##*,}}"))
    compopt -o nospace 2> /dev/null
}}
_asmplan() {{
    local cur prev path="" word words="" product="" i
    cur="${{COMP_WORDS[COMP_CWORD]}}"
    prev="${{COMP_WORDS[COMP_CWORD-1]}}"
    # The subcommand path typed so far: the words that name subcommands.
    for ((i = 1; i < COMP_CWORD; i++)); do
        word="${{COMP_WORDS[i]}}"
        case "${{path:+$path }}$word" in
{}        esac
    done
    # The value of an option that names a registry entry.
    case "$prev" in
{}    esac
    case "$path" in
{}    esac
    if [[ "$cur" == -* ]]; then
        COMPREPLY=($(compgen -W "$words" -- "$cur"))
        return
    fi
    COMPREPLY=($(compgen -W "$words" -- "$cur"))
    [[ -n "$product" ]] && COMPREPLY+=($(compgen -W "{}" -- "$cur"))
    [[ ${{#COMPREPLY[@]}} -eq 0 ]] && COMPREPLY=($(compgen -f -- "$cur"))
}}
complete -o filenames -F _asmplan asmplan
)",
                       paths, values, words, products);
}

std::string zsh_completion() {
    const Model model;
    std::string paths, words, values, products;
    for (const auto& c : model.commands) {
        if (!c.path.empty()) paths += fmt::format("            \"{}\") path=\"{}\" ;;\n", c.path, c.path);
        words += fmt::format("        \"{}\") opts=({}){} ;;\n", c.path, words_of(c), c.takes_product ? "; product=1" : "");
    }
    for (const auto& [choices, names] : model.names_by_choices()) {
        const std::string list = joined(choices->values);
        if (comma_list(*choices))
            values += fmt::format("        {}) _sequence -s , compadd - {}; return ;;\n", alternatives(names), list);
        else values += fmt::format("        {}) compadd -- {}; return ;;\n", alternatives(names), list);
    }
    if (const OptionChoices* p = model.products()) products = joined(p->values);
    return fmt::format(R"(#compdef asmplan
# zsh completion for asmplan, written from its command-line definition.
_asmplan() {{
    local cur="${{words[CURRENT]}}" prev="${{words[CURRENT-1]}}" path="" word product="" i
    local -a opts
    # The subcommand path typed so far: the words that name subcommands.
    for ((i = 2; i < CURRENT; i++)); do
        word="${{words[i]}}"
        case "${{path:+$path }}$word" in
{}        esac
    done
    # The value of an option that names a registry entry.
    case "$prev" in
{}    esac
    case "$path" in
{}    esac
    if [[ "$cur" == -* ]]; then
        compadd -- ${{(M)opts:#-*}}
        return
    fi
    compadd -- ${{opts:#-*}}
    [[ -n "$product" ]] && compadd -- {}
    _files
}}
_asmplan "$@"
)",
                       paths, values, words, products);
}

std::string fish_completion() {
    const Model model;
    std::vector<std::string> paths;
    for (const auto& c : model.commands)
        if (!c.path.empty()) paths.push_back(fish_quoted(c.path));
    std::string out = fmt::format(R"(# fish completion for asmplan, written from its command-line definition.
set -g __asmplan_paths {}
# The subcommand path typed so far: the words that name subcommands.
function __asmplan_path
    set -l path ""
    for word in (commandline -opc)[2..-1]
        set -l candidate (string trim -- "$path $word")
        if contains -- $candidate $__asmplan_paths
            set path $candidate
        end
    end
    echo $path
end
function __asmplan_is
    set -l path (__asmplan_path)
    test "$path" = "$argv[1]"
end
complete -c asmplan -f
)",
                                  joined(paths));
    const OptionChoices* products = model.products();
    for (const auto& c : model.commands) {
        const std::string condition = "-n " + fish_quoted("__asmplan_is " + fish_quoted(c.path));
        for (const std::string& sub : c.subcommands) {
            std::string description;
            for (const auto& other : model.commands)
                if (other.path == (c.path.empty() ? sub : c.path + " " + sub)) description = other.description;
            out += fmt::format("complete -c asmplan {} -a {} -d {}\n", condition, fish_quoted(sub), fish_quoted(description));
        }
        for (const auto& o : c.options) {
            std::string names;
            for (const auto& n : o.names) names += n.rfind("--", 0) == 0 ? " -l " + n.substr(2) : " -s " + n.substr(1);
            std::string value;
            if (o.choices) value = " -x -a " + fish_quoted(joined(o.choices->values));
            else if (o.takes_value) value = " -r -F";
            out += fmt::format("complete -c asmplan {}{}{} -d {}\n", condition, names, value, fish_quoted(o.description));
        }
        if (c.takes_product) {
            out += fmt::format("complete -c asmplan {} -F\n", condition);
            if (products)
                out += fmt::format("complete -c asmplan {} -a {} -d 'bundled product'\n", condition,
                                   fish_quoted(joined(products->values)));
        }
    }
    return out;
}

}  // namespace asmplan
