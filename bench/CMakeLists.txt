find_package(benchmark REQUIRED)
add_executable(emps_bench throughput.cpp)
target_link_libraries(emps_bench PRIVATE emps_cases benchmark::benchmark)
target_compile_definitions(emps_bench PRIVATE EMPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
