// The step of a method whose iteration is one sweep that moves the pose and its kinematics in place (ccd, fabrik):
// the sweep, then the error and the per-goal errors at the new pose.
#pragma once

#include "ikplay/jacobian.hpp"
#include "ikplay/solvers/solver_method.hpp"

namespace ikplay {

using Sweep = void (*)(const Model&, const std::vector<Goal>&, const JointBounds&, std::vector<double>&,
                       KinematicsData&);

template <Sweep sweep>
class SweepStep final : public MethodStep {
 public:
  StepOutcome iterate(SolverContext& c) override {
    sweep(c.model, c.goals, c.bounds, c.point.pose, c.point.data);
    stackedError(c.point.data, c.goals, c.point.error);
    c.updateErrors();
    return StepOutcome::Moved;
  }
};

}  // namespace ikplay
