# Sources of libsrc/contact.
target_sources(pendular PRIVATE ContactParameters.cpp LinearSpringDashpot.cpp)
