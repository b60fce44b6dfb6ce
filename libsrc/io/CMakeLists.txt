# Sources of libsrc/io.
target_sources(pendularIO PRIVATE
  Application.cpp
  AtomicFile.cpp
  CaseDictionary.cpp
  CaseLock.cpp
  CheckpointFile.cpp
  CheckpointLayout.cpp
  CheckpointWriter.cpp
  CommandLine.cpp
  GnuplotScript.cpp
  H5Attributes.cpp
  H5ErrorScope.cpp
  H5File.cpp
  H5Handle.cpp
  H5Types.cpp
  IniFile.cpp
  KeyTable.cpp
  LammpsDump.cpp
  NumberText.cpp
  OutputFile.cpp
  PvdCollection.cpp
  RowFilter.cpp
  SeriesH5Writer.cpp
  SeriesReader.cpp
  SeriesWriter.cpp
  SummaryWriter.cpp
  SweepTablePath.cpp
  TableWriter.cpp
  VtkErrorScope.cpp
  VtkWriter.cpp
)
# VTK XML writers for VtkWriter (private: the headers of io do not expose VTK; VtkErrorScope.hpp,
# which does, is not installed).
target_link_libraries(pendularIO PRIVATE VTK::CommonCore VTK::CommonDataModel
                      VTK::CommonExecutionModel VTK::CommonMisc VTK::IOXML)
# HDF5 (serial C API) for series.h5 and the checkpoint (private: the headers of io do not expose it).
target_link_libraries(pendularIO PRIVATE hdf5::hdf5)
