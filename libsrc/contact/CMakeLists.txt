# Sources of libsrc/contact.
