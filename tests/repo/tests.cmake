# SPDX-License-Identifier: MIT
# The repository stands alone: every path a tracked file names exists in it,
# and nothing cites a document kept outside it.
add_test(NAME Repo.EveryNamedPathExists
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/repo/check_references.py ${PROJECT_SOURCE_DIR})
set_tests_properties(Repo.EveryNamedPathExists PROPERTIES TIMEOUT 120)
