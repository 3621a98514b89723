# The commit a build comes from, for --version and the outputs' provenance.
set(EMPS_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/emps_commit.hpp)
add_custom_target(emps_commit COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${EMPS_COMMIT_HEADER}
                  -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake BYPRODUCTS ${EMPS_COMMIT_HEADER})
find_package(Threads REQUIRED)
add_library(emps_run h5.cpp checkpoint.cpp io_queue.cpp output.cpp run.cpp version.cpp views.cpp)
add_dependencies(emps_run emps_commit)
target_include_directories(emps_run PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(emps_run PRIVATE EMPS_VERSION="${PROJECT_VERSION}" EMPS_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                          EMPS_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
target_include_directories(emps_run PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(emps_run PUBLIC emps_sim emps_cases nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES}
                      PRIVATE spdlog::spdlog fmt::fmt Threads::Threads)

add_executable(emps_cli main.cpp)
target_link_libraries(emps_cli PRIVATE emps_run CLI11::CLI11 spdlog::spdlog)
