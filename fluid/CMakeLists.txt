add_library(emps_fluid kernels.cpp particles.cpp neighbours.cpp solver.cpp stability.cpp loads.cpp open_channel.cpp)
target_compile_definitions(emps_fluid PUBLIC EMPS_DIM=${EMPS_DIM})
target_link_libraries(emps_fluid PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE fmt::fmt)
