set(EMPS_FLUID_SOURCES kernels.cpp particles.cpp neighbours.cpp solver.cpp stability.cpp loads.cpp open_channel.cpp)
add_library(emps_fluid ${EMPS_FLUID_SOURCES})
target_compile_definitions(emps_fluid PUBLIC EMPS_DIM=${EMPS_DIM})
target_link_libraries(emps_fluid PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE fmt::fmt)

# The 2D build also builds the fluid core in 3D, from the same sources, for
# its unit tests (tests/CMakeLists.txt): both dimensions of the one code base
# are compiled and tested by every build.
if(EMPS_DIM EQUAL 2)
  add_library(emps_fluid3d ${EMPS_FLUID_SOURCES})
  target_compile_definitions(emps_fluid3d PUBLIC EMPS_DIM=3)
  target_link_libraries(emps_fluid3d PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE fmt::fmt)
endif()
