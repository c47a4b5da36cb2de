find_package(benchmark REQUIRED)
add_executable(asmplan_bench asmplan_bench.cpp)
target_link_libraries(asmplan_bench PRIVATE asmplan_cli benchmark::benchmark)
target_compile_definitions(asmplan_bench PRIVATE ASMPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
