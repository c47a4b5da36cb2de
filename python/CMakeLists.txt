# SPDX-License-Identifier: Apache-2.0
# The Python module `asmplan` (pybind11; docs/python.md). Debian's python3 is used unless
# Python_EXECUTABLE says otherwise, so the module matches the system's interpreter.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

# The package build/python/asmplan: the extension asmplan._asmplan, the package's __init__.py
# and py.typed, and the type stubs written from the built extension's signatures.
set(ASMPLAN_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/asmplan)
pybind11_add_module(asmplan_python NO_EXTRAS ${PROJECT_SOURCE_DIR}/src/python/asmplan_python.cpp)
set_target_properties(asmplan_python PROPERTIES OUTPUT_NAME _asmplan LIBRARY_OUTPUT_DIRECTORY ${ASMPLAN_PYTHON_PACKAGE})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/asmplan/__init__.py ${ASMPLAN_PYTHON_PACKAGE}/__init__.py COPYONLY)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/asmplan/py.typed ${ASMPLAN_PYTHON_PACKAGE}/py.typed COPYONLY)
add_custom_command(TARGET asmplan_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1 ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py
          ${CMAKE_BINARY_DIR}/python ${ASMPLAN_PYTHON_PACKAGE}/__init__.pyi
  COMMENT "Writing the type stubs of the asmplan package")
# A change to the stub writer relinks the module, which rewrites the stubs.
set_property(TARGET asmplan_python APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py)
target_link_libraries(asmplan_python PRIVATE asmplan_lib)
target_compile_options(asmplan_python PRIVATE -Wall -Wextra -Werror)

# lib/python3/dist-packages is where Debian's python3 looks under /usr and /usr/local; for
# another prefix, add PREFIX/lib/python3/dist-packages to PYTHONPATH (docs/python.md).
set(ASMPLAN_INSTALL_PYTHONDIR lib/python3/dist-packages CACHE STRING "where the Python module is installed")
install(TARGETS asmplan_python LIBRARY DESTINATION ${ASMPLAN_INSTALL_PYTHONDIR}/asmplan COMPONENT python)
install(FILES ${ASMPLAN_PYTHON_PACKAGE}/__init__.py ${ASMPLAN_PYTHON_PACKAGE}/__init__.pyi ${ASMPLAN_PYTHON_PACKAGE}/py.typed
        DESTINATION ${ASMPLAN_INSTALL_PYTHONDIR}/asmplan COMPONENT python)
set(ASMPLAN_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
