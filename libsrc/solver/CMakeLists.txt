# Sources of libsrc/solver.
target_sources(pendular PRIVATE ContactBatch.cpp DemSolver.cpp)
# errno from sqrt is never used; without it the SIMD contact lanes can use vector sqrt.
set_source_files_properties(ContactBatch.cpp TARGET_DIRECTORY pendular PROPERTIES COMPILE_OPTIONS
                            -fno-math-errno)
