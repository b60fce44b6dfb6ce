# Applications: one folder per solver, each a thin main() over the libraries.
foreach(app binaryCollision shearFlowLiquid shearFlowHeat staticBed)
  add_executable(${app} ${app}/${app}.cpp)
  target_link_libraries(${app} PRIVATE pendularIO pendular_warnings)
endforeach()

# regimeMap: sweeps over the solvers (libsrc/sweep), with MPI when the build has it.
add_executable(regimeMap regimeMap/regimeMap.cpp)
target_link_libraries(regimeMap PRIVATE pendularSweep pendular_warnings)
