# Sources of libsrc/transfer.
