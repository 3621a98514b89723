# The commit a build comes from, for --version and the outputs' provenance.
set(EMPS_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/emps_commit.hpp)
add_custom_target(emps_commit COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${EMPS_COMMIT_HEADER}
                  -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake BYPRODUCTS ${EMPS_COMMIT_HEADER})
find_package(Threads REQUIRED)
foreach(sfx IN LISTS EMPS_SUFFIXES)
  add_library(emps_run${sfx} h5.cpp checkpoint.cpp io_queue.cpp output.cpp run.cpp version.cpp views.cpp)
  add_dependencies(emps_run${sfx} emps_commit)
  target_include_directories(emps_run${sfx} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_compile_definitions(emps_run${sfx} PRIVATE EMPS_VERSION="${PROJECT_VERSION}" EMPS_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                            EMPS_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
  target_include_directories(emps_run${sfx} PUBLIC ${HDF5_INCLUDE_DIRS})
  target_link_libraries(emps_run${sfx} PUBLIC emps_sim${sfx} emps_cases${sfx} nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES}
                        PRIVATE spdlog::spdlog fmt::fmt Threads::Threads)

  add_executable(emps_cli${sfx} main.cpp)
  target_link_libraries(emps_cli${sfx} PRIVATE emps_run${sfx} CLI11::CLI11 spdlog::spdlog)
endforeach()
# Each command line hands a case of the other dimension to the other, its
# neighbour in the same folder (main.cpp): ./emps and the scripts call
# emps_cli whatever the case.
target_compile_definitions(emps_cli PRIVATE EMPS_OTHER_CLI="emps_cli3d")
target_compile_definitions(emps_cli3d PRIVATE EMPS_OTHER_CLI="emps_cli")
