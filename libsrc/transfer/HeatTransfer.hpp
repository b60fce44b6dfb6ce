// Former path of transfer/heat/HeatTransfer.hpp, kept while tests/solver/ThreadsTest.cpp includes
// it. Remove once that test includes the new path (after the solver refactoring has merged).
#pragma once

#include "transfer/heat/HeatTransfer.hpp"
