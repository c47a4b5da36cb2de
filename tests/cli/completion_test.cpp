// SPDX-License-Identifier: Apache-2.0
// The man page and the bash, zsh and fish completions (issue "A package people can install and
// trust", item 7): each shell, run on the script the build writes, completes an option's values
// from the registries (the lists `asmplan algorithms --json` and `objectives --json` give) and
// bundled product names; the man page has the sections a man page has.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/cli_docs.hpp"
#include "../support/cli_run.hpp"

extern char** environ;

namespace asmplan {
namespace {

using nlohmann::json;

// Runs `program args...` (found on PATH), its stdout to a file; nullopt when it is not installed.
std::optional<std::string> run_program(const std::string& program, const std::vector<std::string>& args) {
    bool found = false;
    for (const char* dir : {"/usr/bin", "/bin", "/usr/local/bin"})
        found = found || std::filesystem::exists(std::string(dir) + "/" + program);
    if (!found) return std::nullopt;
    testing::ScratchDir dir;
    const std::string out = dir.path("out.txt");
    std::vector<std::string> all{program};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    const int spawned = posix_spawnp(&pid, program.c_str(), &files, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    if (spawned != 0) return std::nullopt;
    int status = 0;
    ::waitpid(pid, &status, 0);
    return testing::file_text(out);
}

std::set<std::string> words_of(const std::string& text) {
    std::set<std::string> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        // fish writes "value<TAB>description"; bash and zsh one value per line here.
        line = line.substr(0, line.find('\t'));
        if (!line.empty()) out.insert(line);
    }
    return out;
}

std::set<std::string> ids_of(const std::string& listing) {
    std::set<std::string> ids;
    for (const json& entry : json::parse(testing::run({listing, "--json"}).out)) ids.insert(entry.at("id").get<std::string>());
    return ids;
}

struct Completions {
    testing::ScratchDir dir;
    std::string bash = dir.write("asmplan.bash", bash_completion());
    std::string zsh = dir.write("_asmplan", zsh_completion());
    std::string fish = dir.write("asmplan.fish", fish_completion());

    // What each shell offers after `asmplan WORDS...` (the last word is being typed).
    std::optional<std::set<std::string>> bash_offers(const std::vector<std::string>& words) const {
        std::string array = "asmplan";
        for (const auto& w : words) array += " '" + w + "'";
        const auto out = run_program(
            "bash", {"-c", "source '" + bash + "'; COMP_WORDS=(" + array + "); COMP_CWORD=" + std::to_string(words.size()) +
                               "; _asmplan; printf '%s\\n' \"${COMPREPLY[@]}\""});
        return out ? std::optional(words_of(*out)) : std::nullopt;
    }
    // zsh's completion builtins replaced by ones that print what they are given.
    std::optional<std::set<std::string>> zsh_offers(const std::vector<std::string>& words) const {
        std::string array = "asmplan";
        for (const auto& w : words) array += " '" + w + "'";
        const auto out =
            run_program("zsh", {"-c",
                                "compadd() { print -l -- \"${@:#-*}\" }; _files() {}; _sequence() { shift 2; compadd \"$@\" }; "
                                "words=(" +
                                    array + "); CURRENT=" + std::to_string(words.size() + 1) + "; source '" + zsh + "'"});
        return out ? std::optional(words_of(*out)) : std::nullopt;
    }
    std::optional<std::set<std::string>> fish_offers(const std::vector<std::string>& words) const {
        std::string line = "asmplan";
        for (const auto& w : words) line += " " + w;
        const auto out = run_program("fish", {"-c", "source '" + fish + "'; complete -C '" + line + "'"});
        return out ? std::optional(words_of(*out)) : std::nullopt;
    }
};

TEST(Completion, EveryShellCompletesOptionValuesFromTheRegistries) {
    const Completions c;
    std::set<std::string> algorithms = ids_of("algorithms");
    algorithms.insert("auto");
    std::set<std::string> objectives = ids_of("objectives");
    objectives.insert("auto");
    int shells = 0;
    for (const auto& offers : {&Completions::bash_offers, &Completions::zsh_offers, &Completions::fish_offers}) {
        const auto algo = (c.*offers)({"solve", "x.json", "--algo", ""});
        if (!algo) continue;
        ++shells;
        EXPECT_EQ(*algo, algorithms);
        EXPECT_EQ((c.*offers)({"solve", "x.json", "--objective", ""}), objectives);
        EXPECT_EQ((c.*offers)({"plan", "x.json", "--dialect", ""}), (std::set<std::string>{"inform", "krl", "urscript"}));
        const auto product = (c.*offers)({"plan", "punching_m"});
        ASSERT_TRUE(product);
        EXPECT_TRUE(product->count("punching_machine")) << "no bundled product offered";
        const auto subcommand = (c.*offers)({"sol"});
        ASSERT_TRUE(subcommand);
        EXPECT_TRUE(subcommand->count("solve"));
    }
    if (shells < 3) GTEST_SKIP() << "ran " << shells << " of bash, zsh and fish (scripts/install-deps.sh installs all three)";
}

TEST(Completion, AListOptionCompletesItsLastItem) {
    const Completions c;
    const auto offered = c.bash_offers({"compare", "x.json", "--algos", "ga,c"});
    ASSERT_TRUE(offered) << "bash is missing";
    EXPECT_EQ(*offered, (std::set<std::string>{"ga,cs"}));
}

TEST(Completion, TheManPageHasTheSectionsOfAManPage) {
    const std::string man = man_page();
    for (const char* section : {".SH NAME", ".SH SYNOPSIS", ".SH DESCRIPTION", ".SH OPTIONS", ".SH SUBCOMMANDS", ".SH EXAMPLES",
                                ".SH ENVIRONMENT", ".SH EXIT STATUS", ".SH FILES", ".SH SEE ALSO"})
        EXPECT_NE(man.find(std::string(section) + "\n"), std::string::npos) << section;
    // CLI11's raw type names ("INT:INT in [0 - 65535]") become the type and a stated range.
    EXPECT_EQ(man.find("INT:INT"), std::string::npos);
    EXPECT_NE(man.find("\\-\\-best INT\n"), std::string::npos);
    EXPECT_NE(man.find("(from 1 to 1000)"), std::string::npos);
    for (const char* variable : {"ASMPLAN_RULES_DIR", "ASMPLAN_DATA_DIR", "ASMPLAN_THREE_JS"})
        EXPECT_NE(man.find(variable), std::string::npos);
    EXPECT_NE(man.find(".B 130\n"), std::string::npos);
}

}  // namespace
}  // namespace asmplan
