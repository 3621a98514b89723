foreach(sfx IN LISTS EMPS_SUFFIXES)
  add_library(emps_diagnostics${sfx} metrics.cpp drop_jet.cpp eddies.cpp blocks.cpp probes.cpp)
  target_link_libraries(emps_diagnostics${sfx} PUBLIC emps_cases${sfx} emps_coupling${sfx} nlohmann_json::nlohmann_json
                        PRIVATE fmt::fmt)
endforeach()
