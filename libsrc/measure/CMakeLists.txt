# Sources of libsrc/measure.
