# SPDX-License-Identifier: MIT
# Run at every build: write OUT (a header defining DEBOND_GIT_HASH, the
# commit the sources come from) when it differs from what is there, so that
# summary.json names the commit that was built, not the one configured.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY "${SRC}"
                OUTPUT_VARIABLE hash OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT hash)
  set(hash "unknown")
endif()
set(text "#pragma once\n#define DEBOND_GIT_HASH \"${hash}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
