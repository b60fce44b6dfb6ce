# Sources of libsrc/core.
target_sources(pendular PRIVATE Particles.cpp LeesEdwardsBox.cpp Range.cpp)
