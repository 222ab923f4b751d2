// Private to the CUDA backend: the plain records that the device and the host node of the
// mooring lines exchange every step (cuda/moorings.cu copies them, cuda/moorings_host.cpp
// reads and writes them). No CUDA types: included by host code and by device_data.cuh.
#pragma once

#include "wavetank/solver/physics/rigid_body.hpp"

namespace wavetank::solver::cuda {

/// Device -> host node, after the predictor's body update (Verlet: after the step's one pass):
/// the step's control values.
struct MooringStepIn {
  double t;    ///< the step's start [s]
  double dt;   ///< the step [s]
  int active;  ///< the step runs (Control::active)
  int verlet;  ///< 1: a Verlet step (FloatingBodies::verlet_step's times and poses)
};

/// Host node -> device, per floating body (zero for a body without lines): the lines' force
/// and moment about the body's centre [N], [N m]. [0]: the predictor's, the lines at the step's
/// start (after the host node: at its end, for the next step); [1]: the corrector's, the mean
/// of the step's start and end (FloatingBodies::corrector).
struct MooringLoad {
  physics::V3 force[2];
  physics::V3 moment[2];
};

}  // namespace wavetank::solver::cuda
