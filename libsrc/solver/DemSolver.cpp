// DEM time stepping: velocity Verlet, neighbour list upkeep and the contact pair loop, for the
// contact laws of contact::ContactModel.
#include "solver/DemSolver.hpp"

#include "solver/DemSolverImpl.hpp"

namespace pendular::solver {

template class BasicDemSolver<contact::ContactModel>;

}  // namespace pendular::solver
