# Whole-program tests of the debond command: shipped scenarios, bad input,
# kill and resume, ParaView output, parameter studies.
foreach(t check_shipped bad_input kill_resume vtu_run platen_run tension_energy blade_travel
          bad_checkpoint io_failure output_folder time_step file_specimen_stats
          export_import study dcb run3d tension3d microbond3d_plots microbond3d thermal3d)
  add_test(NAME Run.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runs/${t}.sh $<TARGET_FILE:debond> ${PROJECT_SOURCE_DIR})
  # Exit code 77: the test could not run here (a missing optional tool) and says so.
  set_tests_properties(Run.${t} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
# check builds each specimen as run does: the microbond ones pack for tens of seconds.
set_tests_properties(Run.check_shipped PROPERTIES TIMEOUT 900)
