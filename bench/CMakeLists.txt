find_package(benchmark REQUIRED)
add_executable(emps_bench throughput.cpp)
target_link_libraries(emps_bench PRIVATE emps_cases benchmark::benchmark)
target_compile_definitions(emps_bench PRIVATE EMPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

foreach(sfx IN LISTS EMPS_SUFFIXES)
  add_executable(emps_memory${sfx} memory.cpp)
  target_link_libraries(emps_memory${sfx} PRIVATE emps_sim${sfx} fmt::fmt)
  target_compile_definitions(emps_memory${sfx} PRIVATE EMPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()

add_executable(emps_sync sync.cpp)
target_link_libraries(emps_sync PRIVATE benchmark::benchmark OpenMP::OpenMP_CXX)
