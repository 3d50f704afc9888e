# SPDX-License-Identifier: MIT
# `cmake --install <build> --prefix P`: the libraries, the programs, the
# headers under P/include/debond/<layer>/ and the shipped scenarios under
# P/share/debond/scenarios, with a CMake package (docs/library.md):
#   find_package(debond CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE debond::debond)   # or debond::core, ...
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(DEBOND_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/debond)

# Headers include each other as "world/world.h": consumers get both
# P/include (for <debond/world/world.h>) and P/include/debond.
target_include_directories(debond_options INTERFACE
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/debond>)
# scenario/tree.h and scenario/reader.h include toml++ (a private link of the
# library in this build).
target_link_libraries(debond_scenario INTERFACE $<INSTALL_INTERFACE:tomlplusplus::tomlplusplus>)

# Every library links all of the others it needs; debond::debond links all.
add_library(debond_all INTERFACE)
target_link_libraries(debond_all INTERFACE debond_core debond_specimen debond_io debond_scenario
  debond_setup debond_calibrate debond_report debond_run debond_dcb_core)

set(DEBOND_EXPORTED_LIBS debond_options debond_core debond_specimen debond_io debond_scenario
  debond_setup debond_calibrate debond_report debond_run debond_dcb_core)
foreach(lib IN LISTS DEBOND_EXPORTED_LIBS)
  string(REGEX REPLACE "^debond_" "" name ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${name})
endforeach()
set_target_properties(debond_dcb_core PROPERTIES EXPORT_NAME dcb)
set_target_properties(debond_all PROPERTIES EXPORT_NAME debond)

install(TARGETS ${DEBOND_EXPORTED_LIBS} debond_all EXPORT debondTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS debond RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/debond
  FILES_MATCHING PATTERN "*.h")
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/debond/scenarios)
# The plot scripts a run calls (run/run_driver.cpp, dcb/dcb_driver.cpp look
# here when the source tree they were built from is gone).
install(PROGRAMS scripts/plot_history.py scripts/plot_dcb.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/debond/scripts)

install(EXPORT debondTargets NAMESPACE debond:: DESTINATION ${DEBOND_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/debondConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/debondConfig.cmake
  INSTALL_DESTINATION ${DEBOND_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/debondConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/debondConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/debondConfigVersion.cmake
  DESTINATION ${DEBOND_INSTALL_CMAKEDIR})
