# Sources of libsrc/transfer: the liquid models and their pass (liquid/), heat conduction and
# its pass (heat/), and what both use beside them.
target_sources(pendular PRIVATE
  SspRk2.cpp
  heat/HeatConduction.cpp
  heat/HeatContext.cpp
  heat/HeatTransfer.cpp
  heat/NoHeat.cpp
  liquid/BridgeRules.cpp
  liquid/LiquidBridge.cpp
  liquid/LiquidContext.cpp
  liquid/LiquidInventory.cpp
  liquid/LiquidModelRegistry.cpp
  liquid/LiquidTransfer.cpp
  liquid/ModelA.cpp
  liquid/ModelB1.cpp
  liquid/ModelB2.cpp
  liquid/ModelC.cpp
  liquid/NoLiquid.cpp)
