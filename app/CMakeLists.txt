add_library(emps_run h5.cpp checkpoint.cpp output.cpp run.cpp)
target_include_directories(emps_run PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(emps_run PUBLIC emps_sim emps_cases nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES}
                      PRIVATE spdlog::spdlog fmt::fmt)

add_executable(emps_cli main.cpp)
target_link_libraries(emps_cli PRIVATE emps_run CLI11::CLI11 spdlog::spdlog)
