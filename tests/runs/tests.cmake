# Whole-program tests of the debond command: shipped scenarios, bad input,
# kill and resume, ParaView output.
foreach(t check_shipped bad_input kill_resume vtu_run file_specimen_stats)
  add_test(NAME Run.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runs/${t}.sh $<TARGET_FILE:debond> ${PROJECT_SOURCE_DIR})
  set_tests_properties(Run.${t} PROPERTIES TIMEOUT 300)
endforeach()
