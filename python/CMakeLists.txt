# SPDX-License-Identifier: MIT
# The Python module (docs/python.md): the extension debond._debond and the
# pure-Python package around it, both under <build>/python so that
#   PYTHONPATH=<build>/python python3 -c "import debond"
# works from the build folder. Skipped with a message when pybind11 or the
# Python headers are missing (scripts/install-deps.sh installs both).
if(DEBOND_SANITIZE)
  message(STATUS "debond: the Python module is not built with the sanitizers")
  return()
endif()
# The system interpreter, whose Debian packages (numpy, pytest, matplotlib)
# install-deps.sh provides, unless one is named.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "debond: pybind11 or the Python 3 headers not found: the Python module is "
                 "skipped (scripts/install-deps.sh installs pybind11-dev and python3-dev)")
  if(DEBOND_BUILD_TESTS)
    # Exit code 77: ctest reports the suite as skipped, not passed.
    add_test(NAME Python.pytest COMMAND sh -c "echo 'the Python module was not built'; exit 77")
    set_tests_properties(Python.pytest PROPERTIES SKIP_RETURN_CODE 77)
  endif()
  return()
endif()

set(DEBOND_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
# No link-time optimisation (the engine's code is compiled as for the
# programs; a slow link on few cores gains nothing here).
pybind11_add_module(debond_python MODULE NO_EXTRAS _debond.cpp)
set_target_properties(debond_python PROPERTIES OUTPUT_NAME _debond CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${DEBOND_PYTHON_DIR}/debond)
target_link_libraries(debond_python PRIVATE debond_run debond_report debond_scenario)

# The package's Python files, copied at every build where they changed, and
# the paths the package needs to know (the program, the source tree).
set(package_files __init__.py _toml.py _history.py)
set(copied)
foreach(f IN LISTS package_files)
  add_custom_command(OUTPUT ${DEBOND_PYTHON_DIR}/debond/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/debond/${f}
            ${DEBOND_PYTHON_DIR}/debond/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/debond/${f})
  list(APPEND copied ${DEBOND_PYTHON_DIR}/debond/${f})
endforeach()
file(GENERATE OUTPUT ${DEBOND_PYTHON_DIR}/debond/_paths.py CONTENT
"# Written by the build.\nprogram = \"$<TARGET_FILE:debond>\"\nsource_dir = \"${PROJECT_SOURCE_DIR}\"\n")
add_custom_target(debond_python_files ALL DEPENDS ${copied})
add_dependencies(debond_python debond_python_files)

if(DEBOND_BUILD_TESTS)
  # The module's suite (tests/python), with the module of this build. No
  # cache folder is written into the source tree.
  add_test(NAME Python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${PROJECT_SOURCE_DIR}/tests/python
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(Python.pytest PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${DEBOND_PYTHON_DIR};OMP_NUM_THREADS=1;DEBOND_PROGRAM=$<TARGET_FILE:debond>")
endif()
