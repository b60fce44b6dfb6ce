# Sources of libsrc/solver.
target_sources(pendular PRIVATE DemSolver.cpp)
