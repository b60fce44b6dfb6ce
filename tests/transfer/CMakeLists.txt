# Tests of transfer.
pendular_add_test_binary(transferTests
  SOURCES
    HeatModelRegistryTest.cpp
    HeatTransferTest.cpp
    BridgeRulesTest.cpp
    LiquidBridgeTest.cpp
    LiquidInventoryTest.cpp
    LiquidModelRegistryTest.cpp
    LiquidTransferTest.cpp
    ModelATest.cpp
    ModelB1Test.cpp
    ModelB2Test.cpp
    ModelCTest.cpp
  LIBS pendular::pendular)
