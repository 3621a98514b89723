cmake_minimum_required(VERSION 3.25)
project(emps LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(EMPS_DIM 2 CACHE STRING "Number of space dimensions")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(PkgConfig REQUIRED)
# Debian 12 ships Bullet's double-precision build only through pkg-config.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(GTest REQUIRED)

add_compile_options(-Wall -Wextra)
include_directories(${CMAKE_SOURCE_DIR})

add_subdirectory(fluid)
# rigid and coupling: issue 4
#add_subdirectory(rigid)
#add_subdirectory(coupling)
add_subdirectory(cases)
add_subdirectory(app)
#add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
