# Tests of cohesion: the bridge force laws, their parameters and registries.
pendular_add_test_binary(cohesionTests
  SOURCES
    BridgeForceContextTest.cpp
    BridgeForceTest.cpp
    BridgeForceParametersTest.cpp
    BridgeForceResolutionTest.cpp
    BridgeLaneTest.cpp
    CapillaryModelRegistryTest.cpp
    CohesionNumbersTest.cpp
    PitoisViscousTest.cpp
    RabinovichCapillaryTest.cpp
    ViscousModelRegistryTest.cpp
    WillettCapillaryTest.cpp
  LIBS pendular::pendular)
