# Sources of libsrc/boundary.
target_sources(pendular PRIVATE FixedLayers.cpp)
