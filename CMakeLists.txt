cmake_minimum_required(VERSION 3.25)
project(emps VERSION 0.9.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# Every module that depends on the number of space dimensions is built twice
# from the same sources: NAME in 2D and NAME3d in 3D (fluid/dim.hpp reads
# EMPS_DIM, which emps_fluid passes on to everything linked to it). Each
# module's CMakeLists loops over these suffixes.
set(EMPS_SUFFIXES "" 3d)
function(emps_dim_of suffix out)
  if(suffix STREQUAL "3d")
    set(${out} 3 PARENT_SCOPE)
  else()
    set(${out} 2 PARENT_SCOPE)
  endif()
endfunction()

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
add_subdirectory(rigid)
add_subdirectory(coupling)
add_subdirectory(cases)
add_subdirectory(diagnostics)
add_subdirectory(sim)
add_subdirectory(app)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
