// Former path of transfer/liquid/ModelC.hpp, kept while tests/solver/ThreadsTest.cpp includes it.
// Remove once that test includes the new path (after the solver refactoring has merged).
#pragma once

#include "transfer/liquid/ModelC.hpp"
