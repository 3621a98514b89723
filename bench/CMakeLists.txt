find_package(benchmark REQUIRED)
add_executable(emps_bench throughput.cpp)
target_link_libraries(emps_bench PRIVATE emps_cases benchmark::benchmark)
target_compile_definitions(emps_bench PRIVATE EMPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(emps_memory memory.cpp)
target_link_libraries(emps_memory PRIVATE emps_cases fmt::fmt)
target_compile_definitions(emps_memory PRIVATE EMPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(emps_sync sync.cpp)
target_link_libraries(emps_sync PRIVATE benchmark::benchmark OpenMP::OpenMP_CXX)
