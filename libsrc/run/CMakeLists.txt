# Sources of libsrc/run: the run drivers behind the applications (read a case, run, write).
target_sources(pendularIO PRIVATE ParticleParameters.cpp ProgressReporter.cpp BinaryCollisionRun.cpp
               ShearFlowRun.cpp SeriesColumns.cpp RunLoop.cpp SampleAverager.cpp SteadyStateMonitor.cpp CheckpointPolicy.cpp RunSummary.cpp ShearSetup.cpp DivergenceGuard.cpp Transport.cpp TransportRegistry.cpp LiquidTransport.cpp
               HeatTransport.cpp StaticBedRun.cpp StopRequest.cpp StateCheckpoint.cpp
               BridgeForceInput.cpp RunOutputs.cpp RunInputs.cpp ResourceCheck.cpp CostModel.cpp RunPlan.cpp
               CaseRunner.cpp SolverRegistry.cpp SizeDistributionInput.cpp)
