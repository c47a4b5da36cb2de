# SPDX-License-Identifier: Apache-2.0
# The Debian packages (cpack in the build directory; scripts/test-deb.sh installs them into a
# fresh Debian root): `asmplan` holds the program, its rules, data, man page, completions and
# example, with its library dependencies computed by dpkg-shlibdeps; `asmplan-dev` holds the
# static libraries, headers and CMake package, and depends on the -dev packages they need.
set(ASMPLAN_DEB_MAINTAINER "asmplan maintainers <maintainers@asmplan.invalid>"
    CACHE STRING "the Maintainer field of the Debian packages (set it to the publisher's address)")

# /usr/share/doc/asmplan: the copyright file and the changelog Debian policy asks for.
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/changelog.Debian.gz
  COMMAND gzip -9n -c ${CMAKE_CURRENT_SOURCE_DIR}/packaging/debian/changelog > ${CMAKE_BINARY_DIR}/changelog.Debian.gz
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/packaging/debian/changelog
  COMMENT "Compressing the Debian changelog")
add_custom_target(debian_changelog ALL DEPENDS ${CMAKE_BINARY_DIR}/changelog.Debian.gz)
foreach(component runtime dev)
  if(component STREQUAL "runtime")
    set(doc_dir ${CMAKE_INSTALL_DATADIR}/doc/asmplan)
  else()
    set(doc_dir ${CMAKE_INSTALL_DATADIR}/doc/asmplan-dev)
  endif()
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/packaging/debian/copyright ${CMAKE_BINARY_DIR}/changelog.Debian.gz
          DESTINATION ${doc_dir} COMPONENT ${component})
endforeach()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME asmplan)
set(CPACK_PACKAGE_VENDOR "the asmplan authors")
set(CPACK_PACKAGE_CONTACT "${ASMPLAN_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${ASMPLAN_DEB_MAINTAINER}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# A packaging revision: the package is not Debian-native (its changelog is changelog.Debian.gz).
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME asmplan)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "graphviz, libjs-three, chromium")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "robotic assembly planning: tools, sequences, robot programs
asmplan plans robotic assembly. Given a product (its parts, from which
directions each can go in, what must come before what, how stable each pair
is, and the tools each part can be handled with), or a STEP assembly, and
the workcell, it chooses a gripper or tool for every part with CLIPS rules,
finds the feasible assembly sequence with the fewest tool and direction
changes and the most stable subassemblies, proves it optimal where that is
possible, plans the robot's tasks and writes the robot program (Yaskawa
INFORM, KUKA KRL or Universal Robots URScript) with its cycle time.
.
It also compares the sequencing algorithms of the literature (genetic,
cuckoo search, ant colony, particle swarm, harmony search, simulated
annealing, branch and bound, dynamic programming) on the same model and the
same objective, and serves a local web page to plan from a browser.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME asmplan-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(ASMPLAN_DEV_DEPENDS "asmplan (= ${PROJECT_VERSION}-${CPACK_DEBIAN_PACKAGE_RELEASE}), libfmt-dev, nlohmann-json3-dev, libsqlite3-dev, libclips-dev, zlib1g-dev")
if(ASMPLAN_WITH_CAD)
  string(APPEND ASMPLAN_DEV_DEPENDS ", libocct-data-exchange-dev, libocct-modeling-algorithms-dev, libocct-ocaf-dev")
endif()
string(APPEND ASMPLAN_DEV_DEPENDS ", liborocos-kdl-dev, libfcl-dev, libompl-dev, libeigen3-dev")
if(ASMPLAN_WITH_POSTGRESQL)
  string(APPEND ASMPLAN_DEV_DEPENDS ", libpq-dev")
endif()
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "${ASMPLAN_DEV_DEPENDS}")
set(CPACK_COMPONENT_DEV_DESCRIPTION
    "robotic assembly planning: the C++ library and its headers
The planning layer of asmplan (products, feasibility, objectives, the
sequencing algorithms, resource selection, task plans, robot programs) as
static libraries with their headers and a CMake package:
find_package(asmplan) gives asmplan::asmplan and its components.")
include(CPack)
