add_library(emps_coupling blocks.cpp block_state.cpp)
target_link_libraries(emps_coupling PUBLIC emps_fluid emps_rigid nlohmann_json::nlohmann_json)
