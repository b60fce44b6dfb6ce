# libsrc/sweep: parameter sweeps (regimeMap) over the solvers, on local processes or MPI ranks.
add_library(pendularSweep SHARED
  LocalPool.cpp
  PointEnd.cpp
  PointRunner.cpp
  Sweep.cpp
  SweepDict.cpp
  SweepPoint.cpp
)
target_link_libraries(pendularSweep PUBLIC pendularIO PRIVATE pendular_warnings
                      pendular_optimise)
if(MPI_C_FOUND)
  target_sources(pendularSweep PRIVATE MpiPool.cpp)
  target_link_libraries(pendularSweep PUBLIC MPI::MPI_C)
  # The C API only: no C++ bindings (deprecated, and they need a library of their own).
  target_compile_definitions(pendularSweep PUBLIC PENDULAR_HAVE_MPI=1 OMPI_SKIP_MPICXX=1
                             MPICH_SKIP_MPICXX=1)
endif()
