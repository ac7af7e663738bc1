#pragma once
// Algorithms written in Python (extensions.cpp): objectives and grasp planners.
#include <pybind11/pybind11.h>

#include <string>

#include "graspack/packing/objective.hpp"

/// A Python function of a Candidate (a number or a tuple of 1-4) as an
/// objective named `name` in errors.
graspack::packing::ObjectivePtr python_objective(pybind11::function fn, const std::string& name);
/// Candidate, Camera, _register_objective and _register_planner.
void bind_extensions(pybind11::module_& m);
