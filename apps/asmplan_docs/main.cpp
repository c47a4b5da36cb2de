// SPDX-License-Identifier: Apache-2.0
// Writes the man page or a shell completion of asmplan (build step; see CMakeLists.txt).
#include <iostream>
#include <string>

#include "cli/cli_docs.hpp"

int main(int argc, char** argv) {
    const std::string what = argc > 1 ? argv[1] : "";
    if (what == "man") std::cout << asmplan::man_page();
    else if (what == "bash-completion") std::cout << asmplan::bash_completion();
    else if (what == "zsh-completion") std::cout << asmplan::zsh_completion();
    else if (what == "fish-completion") std::cout << asmplan::fish_completion();
    else {
        std::cerr << "usage: asmplan_docs man|bash-completion|zsh-completion|fish-completion\n";
        return 2;
    }
    return 0;
}
