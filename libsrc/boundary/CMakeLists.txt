# Sources of libsrc/boundary.
