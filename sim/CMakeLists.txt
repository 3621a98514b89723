add_library(emps_sim simulation.cpp state.cpp)
target_link_libraries(emps_sim PUBLIC emps_diagnostics emps_cases emps_coupling emps_fluid nlohmann_json::nlohmann_json)
