# Sources of libsrc/core.
