# Sources of libsrc/contact.
target_sources(pendular PRIVATE ContactParameters.cpp HertzMindlin.cpp
                                LinearSpringDashpot.cpp)
