# pendular: DEM of liquid and heat transport through sheared beds of wet particles.
cmake_minimum_required(VERSION 3.20)
project(pendular VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PENDULAR_NATIVE "Optimise for the build machine (-march=native)" ON)
option(PENDULAR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PENDULAR_CCACHE "Compile through ccache when it is installed (faster rebuilds)" ON)

if(PENDULAR_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(PENDULAR_CCACHE_PROGRAM ccache)
  if(PENDULAR_CCACHE_PROGRAM)
    set(CMAKE_C_COMPILER_LAUNCHER ${PENDULAR_CCACHE_PROGRAM})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${PENDULAR_CCACHE_PROGRAM})
  endif()
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_BUILD_RPATH ${PROJECT_BINARY_DIR}/lib)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED COMPONENTS program_options)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(Ceres REQUIRED)
# OpenMPI for sweeps across ranks (regimeMap under mpirun); without it regimeMap runs locally.
option(PENDULAR_MPI "Build regimeMap with MPI (mpirun -np K regimeMap)" ON)
if(PENDULAR_MPI)
  find_package(MPI COMPONENTS C)
endif()
find_package(benchmark QUIET)

# One interface target carries the warning set (conventions.md).
add_library(pendular_warnings INTERFACE)
target_compile_options(pendular_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_library(pendular_optimise INTERFACE)
if(PENDULAR_NATIVE)
  target_compile_options(pendular_optimise INTERFACE $<$<CONFIG:Release>:-march=native>)
endif()

configure_file(libsrc/core/Version.hpp.in ${PROJECT_BINARY_DIR}/include/core/Version.hpp @ONLY)

add_subdirectory(libsrc)
add_subdirectory(applications)
add_subdirectory(utilities)

if(PENDULAR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
