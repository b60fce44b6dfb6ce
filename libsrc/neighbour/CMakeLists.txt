# Sources of libsrc/neighbour.
target_sources(pendular PRIVATE PairIncidence.cpp VerletList.cpp)
