foreach(sfx IN LISTS EMPS_SUFFIXES)
  add_library(emps_sim${sfx} simulation.cpp state.cpp)
  target_link_libraries(emps_sim${sfx} PUBLIC emps_diagnostics${sfx} emps_cases${sfx} emps_coupling${sfx} emps_fluid${sfx}
                        nlohmann_json::nlohmann_json)
endforeach()
