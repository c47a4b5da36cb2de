# SPDX-License-Identifier: Apache-2.0
# A separate project that uses the installed asmplan package, as an integrator would.
cmake_minimum_required(VERSION 3.25)
project(asmplan_consumer LANGUAGES CXX)
find_package(asmplan 0.1 REQUIRED)
add_executable(plan_motor_drive plan_motor_drive.cpp)
target_link_libraries(plan_motor_drive PRIVATE asmplan::asmplan)
target_compile_definitions(plan_motor_drive PRIVATE ASMPLAN_SHARE_DIR="${asmplan_SHARE_DIR}")
