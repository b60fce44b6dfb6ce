# Sources of libsrc/transfer.
target_sources(pendular PRIVATE
  HeatConduction.cpp
  HeatContext.cpp
  HeatModelRegistry.cpp
  HeatTransfer.cpp
  BridgeRules.cpp
  LiquidBridge.cpp
  LiquidContext.cpp
  LiquidInventory.cpp
  LiquidModelRegistry.cpp
  LiquidTransfer.cpp
  ModelA.cpp
  ModelB1.cpp
  ModelB2.cpp
  ModelC.cpp
  NoHeat.cpp
  NoLiquid.cpp)
