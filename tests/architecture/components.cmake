# SPDX-License-Identifier: Apache-2.0
# The components of docs/design.md ("Components") against the build's own graph: configures the
# tree with `cmake --graphviz` and compares the links between the component targets with the
# design's table, both ways. Run as `cmake -DSOURCE_DIR=... -DWORK_DIR=... -P components.cmake`.
cmake_policy(VERSION 3.25)
set(COMPONENTS asmplan_core asmplan_cad asmplan_rules asmplan_robot asmplan_lib asmplan_server asmplan_cli)

file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR} --graphviz=${WORK_DIR}/graph.dot
                        -DASMPLAN_BUILD_TESTS=OFF -DASMPLAN_BUILD_BENCH=OFF -DASMPLAN_BUILD_PYTHON=OFF
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring for the graph failed:\n${out}\n${err}")
endif()

# The build's edges: graphviz writes `"nodeA" -> "nodeB" ... // a -> b`.
set(built "")
file(STRINGS ${WORK_DIR}/graph.dot lines REGEX "// [^ ]+ -> [^ ]+$")
foreach(line ${lines})
  string(REGEX REPLACE ".*// ([^ ]+) -> ([^ ]+)$" "\\1;\\2" edge "${line}")
  list(GET edge 0 from)
  list(GET edge 1 to)
  if(from IN_LIST COMPONENTS AND to IN_LIST COMPONENTS)
    list(APPEND built "${from} -> ${to}")
  endif()
endforeach()

# The design's edges: rows `| \`target\` | folders | \`a\` \`b\` | optional |`.
set(designed "")
file(STRINGS ${SOURCE_DIR}/docs/design.md rows REGEX "^\\| `asmplan_[a-z]+` \\|")
foreach(row ${rows})
  string(REGEX REPLACE "^\\| `([a-z_]+)` \\|[^|]*\\|([^|]*)\\|.*" "\\1;\\2" cells "${row}")
  list(GET cells 0 from)
  list(GET cells 1 links)
  string(REGEX MATCHALL "asmplan_[a-z]+" targets "${links}")
  foreach(to ${targets})
    list(APPEND designed "${from} -> ${to}")
  endforeach()
endforeach()

list(SORT built)
list(REMOVE_DUPLICATES built)
list(SORT designed)
set(problems "")
foreach(edge ${built})
  if(NOT edge IN_LIST designed)
    string(APPEND problems "  the build links ${edge}; docs/design.md does not say so\n")
  endif()
endforeach()
foreach(edge ${designed})
  if(NOT edge IN_LIST built)
    string(APPEND problems "  docs/design.md says ${edge}; the build does not link it\n")
  endif()
endforeach()
if(problems)
  message(FATAL_ERROR "the components differ from docs/design.md (Components):\n${problems}")
endif()
list(LENGTH built count)
message(STATUS "components: ${count} links, as docs/design.md says")
