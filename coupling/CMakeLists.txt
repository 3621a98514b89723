add_library(emps_coupling blocks.cpp)
target_link_libraries(emps_coupling PUBLIC emps_fluid emps_rigid)
