add_library(emps_cases case_file.cpp geometry.cpp scene.cpp tank.cpp drop_jet.cpp block_layers.cpp)
target_link_libraries(emps_cases PUBLIC emps_fluid emps_coupling tomlplusplus::tomlplusplus PRIVATE fmt::fmt spdlog::spdlog)
