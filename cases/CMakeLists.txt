foreach(sfx IN LISTS EMPS_SUFFIXES)
  add_library(emps_cases${sfx} case_file.cpp geometry.cpp scene.cpp tank.cpp drop_jet.cpp block_layers.cpp)
  target_link_libraries(emps_cases${sfx} PUBLIC emps_fluid${sfx} emps_coupling${sfx} tomlplusplus::tomlplusplus
                        PRIVATE fmt::fmt spdlog::spdlog)
endforeach()
