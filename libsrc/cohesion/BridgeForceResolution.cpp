// How well a time step resolves the bridge forces: the bounds of docs/physics.md §11.
#include "cohesion/BridgeForceResolution.hpp"

#include "cohesion/CohesionNumbers.hpp"

namespace pendular::cohesion {

double BridgeForceResolution::viscousPerStep(double viscosity, double minSeparation, double density,
                                             double diameter, double timeStep) {
    return 9.0 * viscosity * timeStep / (minSeparation * density * diameter * diameter);
}

double BridgeForceResolution::capillaryOverlap(double surfaceTension, double effectiveRadius,
                                               double stiffness, double diameter) {
    return CohesionNumbers::overStiffness(surfaceTension, effectiveRadius, stiffness, diameter);
}

}  // namespace pendular::cohesion
