// Former path of transfer/liquid/LiquidBridge.hpp, kept while tests/solver/ThreadsTest.cpp includes
// it. Remove once that test includes the new path (after the solver refactoring has merged).
#pragma once

#include "transfer/liquid/LiquidBridge.hpp"
