# SPDX-License-Identifier: Apache-2.0
find_package(benchmark REQUIRED)
add_executable(asmplan_bench asmplan_bench.cpp)
target_link_libraries(asmplan_bench PRIVATE asmplan_cli benchmark::benchmark)
target_compile_definitions(asmplan_bench PRIVATE ASMPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# The CAD import (bench/cad_bench.cpp): builds its 100-part assembly with OpenCASCADE.
if(ASMPLAN_WITH_CAD)
  add_executable(asmplan_cad_bench cad_bench.cpp)
  target_link_libraries(asmplan_cad_bench PRIVATE asmplan_cli benchmark::benchmark TKPrim TKBO ${ASMPLAN_OCCT_LIBRARIES})
  target_include_directories(asmplan_cad_bench SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_compile_definitions(asmplan_cad_bench PRIVATE ASMPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

# The collision check of motions (bench/collision_bench.cpp).
add_executable(asmplan_collision_bench collision_bench.cpp)
target_link_libraries(asmplan_collision_bench PRIVATE asmplan_cli benchmark::benchmark)
target_compile_definitions(asmplan_collision_bench PRIVATE ASMPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
