add_library(emps_diagnostics metrics.cpp drop_jet.cpp eddies.cpp blocks.cpp probes.cpp)
target_link_libraries(emps_diagnostics PUBLIC emps_cases emps_coupling nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
