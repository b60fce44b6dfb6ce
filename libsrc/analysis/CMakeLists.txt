# Sources of libsrc/analysis.
target_sources(pendularAnalysis PRIVATE CollapseFit.cpp PowerLawFit.cpp)
