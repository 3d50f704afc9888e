set(DEBOND_TEST_LIBS debond_report debond_scenes)
debond_add_test_exe(debond_tests_report report/test_world_report.cpp report/test_loading_walls.cpp
                    report/test_picture3.cpp report/test_interface3.cpp)
