# SPDX-License-Identifier: Apache-2.0
# The Python module `asmplan` (pybind11; docs/python.md). Debian's python3 is used unless
# Python_EXECUTABLE says otherwise, so the module matches the system's interpreter.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(asmplan_python NO_EXTRAS ${PROJECT_SOURCE_DIR}/src/python/asmplan_python.cpp)
set_target_properties(asmplan_python PROPERTIES OUTPUT_NAME asmplan LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(asmplan_python PRIVATE asmplan_lib)
target_compile_options(asmplan_python PRIVATE -Wall -Wextra -Werror)
target_compile_definitions(asmplan_python PRIVATE ASMPLAN_VERSION="${PROJECT_VERSION}")

# lib/python3/dist-packages is where Debian's python3 looks under /usr and /usr/local; for
# another prefix, add PREFIX/lib/python3/dist-packages to PYTHONPATH (docs/python.md).
set(ASMPLAN_INSTALL_PYTHONDIR lib/python3/dist-packages CACHE STRING "where the Python module is installed")
install(TARGETS asmplan_python LIBRARY DESTINATION ${ASMPLAN_INSTALL_PYTHONDIR} COMPONENT python)
set(ASMPLAN_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
