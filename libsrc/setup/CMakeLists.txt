# Sources of libsrc/setup.
