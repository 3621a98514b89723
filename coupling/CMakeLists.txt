foreach(sfx IN LISTS EMPS_SUFFIXES)
  add_library(emps_coupling${sfx} blocks.cpp block_state.cpp)
  target_link_libraries(emps_coupling${sfx} PUBLIC emps_fluid${sfx} emps_rigid nlohmann_json::nlohmann_json)
endforeach()
