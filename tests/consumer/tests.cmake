# SPDX-License-Identifier: MIT
# The installed copy: a project of its own finds it with find_package(debond),
# builds against it and checks two discs in contact (tests/consumer/run.sh).
add_test(NAME Install.ConsumerBuildsAgainstInstalledCopy
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER})
set_tests_properties(Install.ConsumerBuildsAgainstInstalledCopy PROPERTIES TIMEOUT 600
  SKIP_RETURN_CODE 77)
