# Tests of transfer, mirroring libsrc/transfer: liquid/ and heat/.
pendular_add_test_binary(transferTests
  SOURCES
    TwoRankHostTest.cpp
    heat/HeatModelRegistryTest.cpp
    heat/HeatTransferTest.cpp
    liquid/BridgeRulesTest.cpp
    liquid/LiquidBridgeTest.cpp
    liquid/LiquidInventoryTest.cpp
    liquid/LiquidModelRegistryTest.cpp
    liquid/LiquidTransferTest.cpp
    liquid/ModelATest.cpp
    liquid/ModelB1Test.cpp
    liquid/ModelB2Test.cpp
    liquid/ModelCTest.cpp
  LIBS pendular::pendular)
