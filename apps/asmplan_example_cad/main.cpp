// SPDX-License-Identifier: Apache-2.0
// Writes the project's own STEP example (cad/bracket_example.hpp) at build time:
// asmplan_example_cad OUT.stp
#include <iostream>
#include <string>

#include "cad/bracket_example.hpp"
#include "util/errors.hpp"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: asmplan_example_cad OUT.stp\n";
        return 2;
    }
    try {
        asmplan::write_bracket_example(argv[1]);
    } catch (const asmplan::InputError& e) {
        std::cerr << "asmplan_example_cad: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
