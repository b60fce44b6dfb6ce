# pendular: DEM of liquid and heat transport through sheared beds of wet particles.
cmake_minimum_required(VERSION 3.20)
project(pendular VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Packagers: -DPENDULAR_NATIVE=OFF builds portable binaries (no -march=native); the results are
# the same, the pair loop somewhat slower (docs/performance.md).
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

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_BUILD_RPATH ${PROJECT_BINARY_DIR}/lib)
# Installed binaries find the installed libraries relative to themselves (the prefix can be
# moved; the libraries set "$ORIGIN" themselves), and libraries found outside the system
# directories (e.g. a VTK given by -DVTK_DIR=...) by their path.
file(RELATIVE_PATH pendular_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${pendular_bin_to_lib}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
# Headers go to <prefix>/include/pendular/{core,io,...}/ (includes stay "core/Particles.hpp").
set(PENDULAR_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/pendular)
set(PENDULAR_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/pendular)
set(PENDULAR_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/pendular)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED COMPONENTS program_options)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(VTK REQUIRED
             COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonMisc IOXML)
find_package(Ceres REQUIRED)
# OpenMPI for sweeps across ranks (regimeMap under mpirun); without it regimeMap runs locally.
option(PENDULAR_MPI "Build regimeMap with MPI (mpirun -np K regimeMap)" ON)
if(PENDULAR_MPI)
  find_package(MPI COMPONENTS C)
endif()

# pendular-lammps (libsrc/lammps, applications/pendularLammps): pendular's transfer styles in
# LAMMPS. On by default, built when LAMMPS is found (Debian: lammps liblammps-dev libfmt-dev,
# which Allwmake installs); without it everything else builds, and this says why.
option(PENDULAR_LAMMPS "Build pendular-lammps, LAMMPS with pendular's styles" ON)
set(PENDULAR_WITH_LAMMPS OFF)
if(PENDULAR_LAMMPS)
  find_package(LAMMPS QUIET)
  find_path(PENDULAR_FMT_INCLUDE_DIR fmt/format.h)
  if(LAMMPS_FOUND AND TARGET LAMMPS::lammps AND PENDULAR_FMT_INCLUDE_DIR)
    set(PENDULAR_WITH_LAMMPS ON)
    message(STATUS "pendular-lammps: building against LAMMPS in ${LAMMPS_DIR}")
  else()
    message(STATUS "pendular-lammps: NOT built: LAMMPS (find_package(LAMMPS)) or fmt's headers "
                   "not found; install lammps liblammps-dev libfmt-dev (Debian), or give "
                   "-DLAMMPS_DIR=<dir of LAMMPSConfig.cmake>; -DPENDULAR_LAMMPS=OFF skips it")
  endif()
else()
  message(STATUS "pendular-lammps: not built (PENDULAR_LAMMPS=OFF)")
endif()

# One interface target carries the warning set.
add_library(pendular_warnings INTERFACE)
target_compile_options(pendular_warnings INTERFACE -Wall -Wextra -Wpedantic)

# -O3 for every target of this tree. A directory property: unlike the PUBLIC compile option of
# pendular it replaces, it does not reach the builds of projects that use the installed
# libraries.
add_compile_options($<$<CONFIG:Release>:-O3>)
# -march=native (PENDULAR_NATIVE) for the libraries, where the hot loops are; linked PRIVATE.
add_library(pendular_optimise INTERFACE)
if(PENDULAR_NATIVE)
  target_compile_options(pendular_optimise INTERFACE $<$<CONFIG:Release>:-march=native>)
endif()

configure_file(libsrc/core/Version.hpp.in ${PROJECT_BINARY_DIR}/include/core/Version.hpp @ONLY)

add_subdirectory(libsrc)
add_subdirectory(applications)
add_subdirectory(utilities)
add_subdirectory(etc)
add_subdirectory(tutorials)

# find_package(pendular) for other projects: targets pendular::pendular, pendular::pendularIO.
install(EXPORT pendularTargets NAMESPACE pendular:: FILE pendularTargets.cmake
        DESTINATION ${PENDULAR_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/pendularConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/pendularConfig.cmake
                              INSTALL_DESTINATION ${PENDULAR_INSTALL_CMAKEDIR})
# 0.x: a new minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/pendularConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/pendularConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/pendularConfigVersion.cmake
        DESTINATION ${PENDULAR_INSTALL_CMAKEDIR})

if(PENDULAR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
