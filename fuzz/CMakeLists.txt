# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets, one per reader (docs/reliability.md). Built with clang when
# ASMPLAN_BUILD_FUZZERS is on (the asan preset); run by scripts/fuzz.sh.
# Each links the smallest component its reader lives in.
set(ASMPLAN_FUZZERS product_json csv workcell catalogue plan compare jbi krl urscript relation_matrix sop step_part21 http_request)
set(product_json_component asmplan_core)
set(csv_component asmplan_core)
set(workcell_component asmplan_core)
set(catalogue_component asmplan_core)
set(plan_component asmplan_core)
set(compare_component asmplan_lib)
set(jbi_component asmplan_robot)
set(krl_component asmplan_robot)
set(urscript_component asmplan_robot)
set(relation_matrix_component asmplan_core)
set(sop_component asmplan_core)
set(step_part21_component asmplan_cad)
set(http_request_component asmplan_server)
foreach(name ${ASMPLAN_FUZZERS})
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE ${${name}_component})
  target_compile_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
