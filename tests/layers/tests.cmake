# SPDX-License-Identifier: MIT
# The include graph against the layer table of DESIGN.md ("Architecture in a
# page"): an include of a layer on the includer's own line or above fails,
# naming the file, the line, the include and the two layers.
add_test(NAME Layers.IncludesPointDownwards
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py ${PROJECT_SOURCE_DIR})
# The checker itself, on small trees of its own: a violation is exit 1 with its message.
add_test(NAME Layers.CheckerRefusesUpwardIncludes
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/test_check_layers.py
          ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py)
set_tests_properties(Layers.IncludesPointDownwards Layers.CheckerRefusesUpwardIncludes
  PROPERTIES TIMEOUT 60)
