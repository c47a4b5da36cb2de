# SPDX-License-Identifier: Apache-2.0
# A project that uses asmplan::core alone: configured with the packages of the other components
# hidden (tests/install/install_test.cmake), it shows the core needs only its own dependencies.
cmake_minimum_required(VERSION 3.25)
project(asmplan_core_consumer LANGUAGES CXX)
find_package(asmplan 0.1 REQUIRED COMPONENTS core)
add_executable(count_sequences count_sequences.cpp)
target_link_libraries(count_sequences PRIVATE asmplan::core)
