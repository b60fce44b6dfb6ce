# Sources of libsrc/io.
target_sources(pendularIO PRIVATE
  Application.cpp
  CaseDictionary.cpp
  CommandLine.cpp
  SeriesWriter.cpp
  SummaryWriter.cpp
)
