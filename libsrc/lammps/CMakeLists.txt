# libsrc/lammps: pendular's LAMMPS styles (fix and compute pendular/liquid and pendular/heat, compute
# pendular/bridges) and their host of the transfer passes, for applications/pendularLammps.
# Built only with PENDULAR_LAMMPS (the
# top-level CMakeLists.txt finds LAMMPS and fmt's headers).
add_library(pendularLammps SHARED
  AtomBridges.cpp
  BridgeForceCheck.cpp
  ComputePendularBridges.cpp
  ComputePendularHeat.cpp
  ComputePendularLiquid.cpp
  FixPendularHeat.cpp
  FixPendularLiquid.cpp
  LammpsHost.cpp
  PairListView.cpp
  PendularCompute.cpp
  PendularFix.cpp
  Reservoirs.cpp
  StyleKeywords.cpp
  StyleRegistration.cpp
)
target_include_directories(pendularLammps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..
                           ${PENDULAR_FMT_INCLUDE_DIR})
# LAMMPS's headers need MPI's C++ headers (mpi.h), which LAMMPS::lammps brings.
target_link_libraries(pendularLammps PUBLIC pendular pendularIO LAMMPS::lammps
                      PRIVATE pendular_warnings pendular_optimise)
set_target_properties(pendularLammps PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  INSTALL_RPATH "$ORIGIN")
install(TARGETS pendularLammps LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
