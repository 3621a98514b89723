include(GoogleTest)

add_executable(unit_tests unit/kernels_test.cpp unit/operators_test.cpp unit/neighbours_test.cpp unit/case_file_test.cpp)
target_link_libraries(unit_tests PRIVATE emps_run GTest::gtest_main)
gtest_discover_tests(unit_tests PROPERTIES LABELS unit)

#add_executable(validation_tests validation/hydrostatic_test.cpp validation/dam_break_test.cpp)
#target_link_libraries(validation_tests PRIVATE emps_run GTest::gtest_main)
#target_compile_definitions(validation_tests PRIVATE EMPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
#gtest_discover_tests(validation_tests PROPERTIES LABELS validation DISCOVERY_TIMEOUT 30)
