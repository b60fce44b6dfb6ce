# Sources of libsrc/neighbour.
