include(GoogleTest)

# The fluid core's tests link the fluid library alone: the build shows that it stands without the rest.
set(EMPS_FLUID_TESTS unit/kernels_test.cpp unit/operators_test.cpp unit/neighbours_test.cpp unit/fault_test.cpp
    unit/loads_test.cpp unit/open_channel_test.cpp)
add_executable(fluid_unit_tests ${EMPS_FLUID_TESTS})
target_link_libraries(fluid_unit_tests PRIVATE emps_fluid GTest::gtest_main)
gtest_discover_tests(fluid_unit_tests PROPERTIES LABELS unit)
# The same tests on the fluid core in 3D (fluid/CMakeLists.txt), named 3d:...
if(TARGET emps_fluid3d)
  add_executable(fluid_unit_tests_3d ${EMPS_FLUID_TESTS})
  target_link_libraries(fluid_unit_tests_3d PRIVATE emps_fluid3d GTest::gtest_main)
  gtest_discover_tests(fluid_unit_tests_3d TEST_PREFIX "3d:" PROPERTIES LABELS 3d)
endif()

# The scene builders, the coupling and the probes in 3D, on the 3D libraries, named 3d:...
add_executable(unit_tests_3d unit/scene_3d_test.cpp unit/coupling_3d_test.cpp unit/probes_3d_test.cpp)
target_link_libraries(unit_tests_3d PRIVATE emps_cases3d emps_diagnostics3d GTest::gtest_main)
target_compile_definitions(unit_tests_3d PRIVATE EMPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(unit_tests_3d TEST_PREFIX "3d:" PROPERTIES LABELS 3d)

add_executable(unit_tests unit/case_file_test.cpp unit/rigid_test.cpp unit/coupling_test.cpp unit/case_fuzz_test.cpp
               unit/cli_test.cpp unit/simulation_test.cpp unit/probes_test.cpp
               unit/eddies_test.cpp)
target_link_libraries(unit_tests PRIVATE emps_run emps_rigid GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE EMPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" EMPS_CLI="$<TARGET_FILE:emps_cli>")
add_dependencies(unit_tests emps_cli)
gtest_discover_tests(unit_tests PROPERTIES LABELS unit)

# Tests that run cases find them (and tests/data) through EMPS_SOURCE_DIR;
# SUFFIX 3d links them to the 3D libraries.
function(emps_case_test name)
  cmake_parse_arguments(ARG "" "SUFFIX" "" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE emps_run${ARG_SUFFIX} fmt::fmt GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE EMPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endfunction()

emps_case_test(validation_tests validation/hydrostatic_test.cpp validation/dam_break_test.cpp validation/blocks_test.cpp
               validation/momentum_test.cpp validation/impact_test.cpp)
gtest_discover_tests(validation_tests TEST_FILTER "-*KnownDiscrepancy*" PROPERTIES LABELS validation COST 100)
# Criteria that the physics does not meet today (docs/validation.md). `./emps test`
# leaves the labels known_discrepancy and long out unless asked: ./emps test -L known_discrepancy
gtest_discover_tests(validation_tests TEST_FILTER "*KnownDiscrepancy*" TEST_PREFIX "known:"
                     PROPERTIES LABELS known_discrepancy)

emps_case_test(validation_tests_3d SUFFIX 3d validation/hydrostatic_3d_test.cpp validation/dam_break_3d_test.cpp
               validation/momentum_3d_test.cpp)
# The 3D dam break is compared with the 2D solver's run of the same case.
target_compile_definitions(validation_tests_3d PRIVATE EMPS_CLI="$<TARGET_FILE:emps_cli>")
add_dependencies(validation_tests_3d emps_cli)
gtest_discover_tests(validation_tests_3d TEST_PREFIX "3d:" PROPERTIES LABELS 3d)

emps_case_test(regression_tests regression/regression_test.cpp regression/interrupt_test.cpp regression/restart_test.cpp)
gtest_discover_tests(regression_tests PROPERTIES LABELS regression)
emps_case_test(regression_tests_3d SUFFIX 3d regression/restart_3d_test.cpp)
gtest_discover_tests(regression_tests_3d TEST_PREFIX "3d:" PROPERTIES LABELS 3d)

# The paper's case as shipped, in the default suite (about 3 minutes on 2
# cores, 6 on one). COST starts it first under ctest -j, also on a fresh
# build that has no record of the tests' times yet.
emps_case_test(paper_tests validation/drop_jet_paper_test.cpp)
gtest_discover_tests(paper_tests TEST_FILTER "-*KnownDiscrepancy*" PROPERTIES LABELS validation TIMEOUT 1800 COST 1000)
gtest_discover_tests(paper_tests TEST_FILTER "*KnownDiscrepancy*" TEST_PREFIX "known:"
                     PROPERTIES LABELS known_discrepancy TIMEOUT 1800)

emps_case_test(long_tests validation/drop_jet_long_test.cpp validation/held_block_long_test.cpp)
gtest_discover_tests(long_tests PROPERTIES LABELS long TIMEOUT 3600)
emps_case_test(long_tests_3d SUFFIX 3d validation/blocks_3d_long_test.cpp validation/drop_jet_3d_long_test.cpp)
gtest_discover_tests(long_tests_3d TEST_PREFIX "3d:" PROPERTIES LABELS long TIMEOUT 3600)

# Stability under stress (docs/stability.md): `./emps test -L stress`; the
# short versions run in the default suite.
emps_case_test(stress_tests stress/stress_test.cpp)
gtest_discover_tests(stress_tests TEST_FILTER "StressShort.*" PROPERTIES LABELS stress_short)
gtest_discover_tests(stress_tests TEST_FILTER "Stress.*" PROPERTIES LABELS stress TIMEOUT 3600)

# The scripts' own logic (Debian's python3, as ./emps uses): the critical finder's search.
add_test(NAME Critical.SearchOnKnownOutcomes COMMAND /usr/bin/python3 -m unittest -v test_critical.Search
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/scripts)
set_tests_properties(Critical.SearchOnKnownOutcomes PROPERTIES LABELS unit ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
# The single-block study's table (scripts/critical_study.py) on a search written by hand.
add_test(NAME Critical.StudyTable COMMAND /usr/bin/python3 -m unittest -v test_critical.Study
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/scripts)
set_tests_properties(Critical.StudyTable PROPERTIES LABELS unit ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
# The armour layer's study table (scripts/armour_study.py) on a sweep written by hand.
add_test(NAME Critical.ArmourStudyTable COMMAND /usr/bin/python3 -m unittest -v test_critical.ArmourStudy
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/scripts)
set_tests_properties(Critical.ArmourStudyTable PROPERTIES LABELS unit ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
# A load cell's statistics (scripts/load_cell.py) on series known in advance.
add_test(NAME LoadCell.StatisticsOfKnownSeries COMMAND /usr/bin/python3 -m unittest -v test_load_cell
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/scripts)
set_tests_properties(LoadCell.StatisticsOfKnownSeries PROPERTIES LABELS unit ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
# The finder on coarse runs of block_dislodgement (about 2 minutes), in the
# default suite. The finder runs two processes at a time: PROCESSORS 2 keeps
# ctest -j2 (./emps test) from starting another test beside it.
add_test(NAME Critical.CoarseStudyBracketsTheThreshold COMMAND /usr/bin/python3 -m unittest -v test_critical.CoarseStudy
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/scripts)
set_tests_properties(Critical.CoarseStudyBracketsTheThreshold PROPERTIES LABELS validation TIMEOUT 1800 PROCESSORS 2
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;EMPS_CLI=$<TARGET_FILE:emps_cli>")

# The figure scripts on a short run: every plot drawn, the animation a picture a frame.
add_test(NAME Figures.PlotsAndAnimationOfARun COMMAND /usr/bin/python3 -m unittest -v test_figures
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/scripts)
set_tests_properties(Figures.PlotsAndAnimationOfARun PROPERTIES LABELS unit TIMEOUT 600
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;EMPS_CLI=$<TARGET_FILE:emps_cli>")

# The finder on a scene whose threshold follows from friction (about a minute).
add_test(NAME Critical.GateSlidesWhereFrictionGivesWay COMMAND /usr/bin/python3 -m unittest -v test_critical.KnownThreshold
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/scripts)
set_tests_properties(Critical.GateSlidesWhereFrictionGivesWay PROPERTIES LABELS validation TIMEOUT 1800 PROCESSORS 2
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;EMPS_CLI=$<TARGET_FILE:emps_cli>")

# The run's XDMF index opened in ParaView, as users open it (pvpython under a
# virtual display; ./emps test installs paraview, python3-paraview and xvfb).
find_program(PVPYTHON pvpython)
find_program(XVFB_RUN xvfb-run)
set(EMPS_PARAVIEW_RUN ${CMAKE_BINARY_DIR}/paraview_run)
add_test(NAME ParaView.OpensRunXmf
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/paraview/check_paraview.sh $<TARGET_FILE:emps_cli> ${CMAKE_SOURCE_DIR}
                 ${EMPS_PARAVIEW_RUN} ${PVPYTHON} ${XVFB_RUN})
set_tests_properties(ParaView.OpensRunXmf PROPERTIES LABELS unit TIMEOUT 600)
