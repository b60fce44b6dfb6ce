# Sources of libsrc/cohesion: the liquid bridge force laws (capillary, viscous), their
# registries and parameters. Part of pendular: the pair loop (solver) inlines their kernels.
target_sources(pendular PRIVATE
  BridgeForceContext.cpp
  BridgeForceParameters.cpp
  BridgeForceResolution.cpp
  NoCapillaryForce.cpp
  NoViscousForce.cpp
  PitoisViscous.cpp
  RabinovichCapillary.cpp
  ViscousModelRegistry.cpp
  WillettCapillary.cpp)
