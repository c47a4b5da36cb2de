// The KRL module reader behind `program --check FILE.src`.
#include "fuzz_input.hpp"
#include "robot/krl_reader.hpp"

ASMPLAN_FUZZ_TARGET({ asmplan::read_krl(text, "FUZZ.src"); })
