# Sources of libsrc/io.
target_sources(pendularIO PRIVATE
  Application.cpp
  CaseDictionary.cpp
  CommandLine.cpp
  PvdCollection.cpp
  SeriesReader.cpp
  SeriesWriter.cpp
  SummaryWriter.cpp
  VtkWriter.cpp
)
# VTK XML writers for VtkWriter (private: the headers of io do not expose VTK).
target_link_libraries(pendularIO PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
