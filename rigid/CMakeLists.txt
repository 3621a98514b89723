add_library(emps_rigid world.cpp)
target_link_libraries(emps_rigid PUBLIC Eigen3::Eigen PRIVATE PkgConfig::BULLET)
