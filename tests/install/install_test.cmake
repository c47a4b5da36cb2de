# SPDX-License-Identifier: Apache-2.0
# The installed tree: `cmake --install` into a prefix; a separate project links the CMake
# package and plans the motor drive; the prefix copied elsewhere runs with no source tree and
# no environment variables (the program and the Python module find share/asmplan beside them).
# Run as: cmake -DBUILD_DIR=... -DWORK_DIR=... -DCONSUMER_DIR=... -DPYTHON=... -P install_test.cmake
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
function(expect text pattern)
  if(NOT text MATCHES "${pattern}")
    message(FATAL_ERROR "expected '${pattern}' in:\n${text}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(installed bin/asmplan lib/libasmplan.a lib/libasmplan_core.a lib/cmake/asmplan/asmplanConfig.cmake
                  include/asmplan/planning/planner.hpp include/asmplan/solvers/registry.hpp
                  share/asmplan/rules/resource-selection.clp share/asmplan/rules/task-planning.clp
                  share/asmplan/data/products/motor_drive.json share/man/man1/asmplan.1.gz
                  share/bash-completion/completions/asmplan)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "not installed: ${installed}")
  endif()
endforeach()
# Only the public API and what it includes: no command line, no server, no Python face.
foreach(private cli python server)
  if(EXISTS ${prefix}/include/asmplan/${private})
    message(FATAL_ERROR "installed, though not part of the API: include/asmplan/${private}")
  endif()
endforeach()
file(GLOB module ${prefix}/lib/python3/dist-packages/asmplan/_asmplan*.so)
if(NOT module)
  message(FATAL_ERROR "the Python module is not installed under lib/python3/dist-packages")
endif()

# Nothing may lead the installed code back to the source tree.
unset(ENV{ASMPLAN_RULES_DIR})
unset(ENV{ASMPLAN_DATA_DIR})

# A separate project finds the package and plans the motor drive (optimum: 12 changes,
# docs/design.md's checked facts).
run(${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/consumer -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run(${WORK_DIR}/consumer/plan_motor_drive)
expect("${out}" "data ${prefix}/share/asmplan/data\n")
expect("${out}" "status optimal\n")
expect("${out}" "changes 12\n")

# asmplan::core alone, with the other components' packages hidden: a base and three parts
# that need only the base are 3! = 6 feasible sequences, all optimal with one tool and one
# direction (tests/install/core_consumer).
run(${CMAKE_COMMAND} -S ${CONSUMER_DIR}/../core_consumer -B ${WORK_DIR}/core_consumer -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_DISABLE_FIND_PACKAGE_orocos_kdl=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenCASCADE=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_fcl=ON -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/core_consumer)
run(${WORK_DIR}/core_consumer/count_sequences)
expect("${out}" "status optimal\nfeasible 6\noptimal 6\nfirst 1\n")

# The prefix copied elsewhere: the program and the module use the copy's rules and data.
set(copy ${WORK_DIR}/elsewhere/asmplan)
file(MAKE_DIRECTORY ${WORK_DIR}/elsewhere)
file(COPY ${prefix}/ DESTINATION ${copy})
run(${copy}/bin/asmplan --version)
expect("${out}" "rules: ${copy}/share/asmplan/rules\n")
expect("${out}" "data: ${copy}/share/asmplan/data\n")
execute_process(COMMAND ${copy}/bin/asmplan plan ${copy}/share/asmplan/data/products/punching_machine.json --select-tools
                        --out ${WORK_DIR}/jobs --date "2026/01/01 00:00"
                WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the copied program failed to plan (${rc}):\n${out}\n${err}")
endif()
expect("${out}" "tools selected by rules/resource-selection.clp")
expect("${out}" "cycle time: [0-9.]+ s")
if(NOT EXISTS ${WORK_DIR}/jobs/PUNCHING.JBI)
  message(FATAL_ERROR "the main job PUNCHING.JBI was not written")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${copy}/lib/python3/dist-packages PYTHONDONTWRITEBYTECODE=1
                        ${PYTHON} -c "import asmplan, os
p = asmplan.load_product(os.path.join('${copy}', 'share/asmplan/data/products/punching_machine.json'))
plan = asmplan.plan(p, select_tools=True, objective='lakshman', date='2026/01/01 00:00')
assert asmplan.__file__.startswith('${copy}'), asmplan.__file__
print('python', plan.status, len(plan.programs), 'PUNCHING.JBI' in plan.programs)"
                WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the copied Python module failed (${rc}):\n${out}\n${err}")
endif()
expect("${out}" "python optimal [0-9]+ True")

# The Debian package (CPack): unpacked, its program runs from its own /usr tree.
find_program(DPKG_DEB dpkg-deb)
if(DPKG_DEB)
  run(${CMAKE_COMMAND} -E chdir ${BUILD_DIR} cpack -G DEB -B ${WORK_DIR}/deb)
  file(GLOB deb ${WORK_DIR}/deb/asmplan_*.deb)
  if(NOT deb)
    message(FATAL_ERROR "cpack wrote no .deb")
  endif()
  run(${DPKG_DEB} -I ${deb})
  # The dependencies dpkg-shlibdeps computed from what the program links (CLIPS is linked
  # statically: Debian's libclips-dev ships only libclips.a).
  expect("${out}" "libfmt9")
  expect("${out}" "libsqlite3-0")
  if(WITH_POSTGRESQL)
    expect("${out}" "libpq5")
  endif()
  expect("${out}" "libstdc\\+\\+6")
  run(${DPKG_DEB} -x ${deb} ${WORK_DIR}/deb/root)
  run(${WORK_DIR}/deb/root/usr/bin/asmplan --version)
  expect("${out}" "rules: ${WORK_DIR}/deb/root/usr/share/asmplan/rules\n")
  run(${WORK_DIR}/deb/root/usr/bin/asmplan check ${WORK_DIR}/deb/root/usr/share/asmplan/data/products/motor_drive.json)
  expect("${out}" "ok: a feasible sequence exists")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
