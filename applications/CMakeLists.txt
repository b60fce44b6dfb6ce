# Applications: one folder per solver, each a thin main() over the libraries.
set(pendular_applications binaryCollision shearFlowLiquid shearFlowHeat staticBed)
foreach(app ${pendular_applications})
  add_executable(${app} ${app}/${app}.cpp)
  target_link_libraries(${app} PRIVATE pendular::pendularIO pendular_warnings)
endforeach()

# regimeMap: sweeps over the solvers (libsrc/sweep), with MPI when the build has it.
add_executable(regimeMap regimeMap/regimeMap.cpp)
target_link_libraries(regimeMap PRIVATE pendularSweep pendular_warnings)

install(TARGETS ${pendular_applications} regimeMap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# pendular-lammps: LAMMPS with pendular's styles (libsrc/lammps), when LAMMPS is found.
if(PENDULAR_WITH_LAMMPS)
  add_executable(pendular-lammps pendularLammps/pendularLammps.cpp)
  target_link_libraries(pendular-lammps PRIVATE pendularLammps pendular_warnings)
  install(TARGETS pendular-lammps RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
