# Sources of libsrc/neighbour.
target_sources(pendular PRIVATE VerletList.cpp)
