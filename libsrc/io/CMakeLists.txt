# Sources of libsrc/io.
