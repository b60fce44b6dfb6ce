# Tests of io.
pendular_add_test_binary(ioTests
  SOURCES
    ApplicationTest.cpp
    CaseDictionaryTest.cpp
    CaseLockTest.cpp
    CheckpointFileTest.cpp
    CheckpointWriterTest.cpp
    CommandLineTest.cpp
    GnuplotScriptTest.cpp
    IniFileTest.cpp
    KeyTableTest.cpp
    LammpsDumpTest.cpp
    NumberTextTest.cpp
    OutputFileTest.cpp
    SeriesH5WriterTest.cpp
    SeriesReaderTest.cpp
    SeriesWriterResumeTest.cpp
    SeriesWriterTest.cpp
    SummaryWriterTest.cpp
    VtkWriterTest.cpp
    WriterTemporariesTest.cpp
  LIBS pendular::pendularIO GTest::gmock)
# VtkWriterTest reads the snapshots back with VTK's own readers.
target_link_libraries(ioTests PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
