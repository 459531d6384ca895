// What an IK method is: its name, label, what it supports, its parameters with defaults, ranges and docs, and its
// step. Each method is declared once, in its own file in this folder, and listed in solver_methods.cpp; the scene
// reader, the bindings, the command line's help, the type declarations' test and the playground all read this table.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "ikplay/solvers/solver_context.hpp"

namespace ikplay {

// A parameter of the `solver` section: one SolverOptions member, read and written by name.
struct SolverParameter {
  using Member =
      std::variant<double SolverOptions::*, int SolverOptions::*, bool SolverOptions::*, LimitsMode SolverOptions::*,
                   std::uint64_t SolverOptions::*, std::vector<double> SolverOptions::*>;
  const char* name;   // the key: SolverOptions' member name (camelCase)
  const char* label;  // for interfaces, e.g. "damping λ"
  const char* doc;    // one line
  Member member;
  double min;  // accepted values, inclusive (a Numbers parameter: every element)
  double max;
  bool positive;  // min is exclusive (tolerances, step sizes)
  // Where a slider starts, ends and steps (equal to min/max when those are finite and convenient).
  double sliderMin, sliderMax, sliderStep;
};

// Every parameter, in the order interfaces show them.
const std::vector<SolverParameter>& solverParameters();
const SolverParameter* findSolverParameter(const std::string& name);

// What a method can do; interfaces enable and explain controls from it.
struct MethodSupport {
  bool jacobian = false;           // builds the Jacobian every iteration (its figures are the method's)
  bool orientation = false;        // orientation goals
  bool multipleEffectors = false;  // several goals solved together
  bool limits = false;             // keeps joint limits (`limits` mode)
  bool nullspace = false;          // null-space bias toward a rest pose (nullspaceGains, restPose)
  bool velocityStep = false;       // its step is a joint velocity integrated by an Euler step (stepSize, clamps)
  bool restarts = false;           // restarts from random poses by its own rule (lm); others restart by the driver's
};

// One iteration of a method over the solver's context (solver_context.hpp). Objects hold the method's own
// workspace, allocated at construction, so memory is what the method needs.
class MethodStep {
 public:
  virtual ~MethodStep() = default;
  // One iteration from context.point; on return context.point (pose, kinematics, Jacobian if used, error) and
  // context.errors are current.
  virtual StepOutcome iterate(SolverContext& context) = 0;
  // The pose was set from outside (reset, new goals): forget adaptive state such as a damping or a trust radius.
  virtual void reset(SolverContext&) {}
  // The damping of the last iteration (dls's lambda, lm's mu), 0 for undamped methods.
  virtual double damping() const { return 0.0; }
  // The matrix this method applies to the error at Jacobian `jacobian` in its current state (J+, the damped
  // inverse with the lambda or mu in force...), and what it is; an empty kind when no single matrix describes the step.
  virtual AppliedInverse inverse(const SolverContext&, const Eigen::MatrixXd&) const { return {}; }
  // Closed-form methods add their solution set to the result (analytic2: both elbows).
  virtual void describe(SolveResult&) const {}
};

struct SolverMethodInfo {
  const char* name;                   // "dls": the scene's solver.method, the command line's --solver, JS
  const char* label;                  // "Damped least squares"
  const char* summary;                // one line: how it works
  std::vector<const char*> formulas;  // its update rule, in TeX, for the playground and lessons
  MethodSupport supports;
  // The parameters it reads besides the common ones (tolerances, iteration and time limits, trace).
  std::vector<const char*> parameters;
  // Its own defaults where they differ from SolverOptions' (name, value).
  std::vector<std::pair<const char*, double>> defaults;
  // Makes its step for a problem that passed checkSolverProblem (solver_problem.hpp); never throws but bad_alloc.
  std::unique_ptr<MethodStep> (*create)(const SolverContext& context);
  // What the method needs of the problem beyond what every method is checked for (analytic2: one target on a planar
  // two-link arm): throws InvalidInput naming the field; nullptr when nothing.
  void (*check)(const Model& model, const std::vector<Goal>& goals) = nullptr;
  // The most joint values it takes (0: the scene's limit only) and why, for the message.
  int maxDof = 0;
  const char* maxDofWhy = "";
};

// Parameters every method reads.
const std::vector<const char*>& commonSolverParameters();

// Every method, in the order interfaces list them.
const std::vector<const SolverMethodInfo*>& solverMethods();
// nullptr when unknown.
const SolverMethodInfo* findSolverMethod(const std::string& name);
// The method or InvalidInput "solver.method: unknown solver "x" (allowed: analytic2, ...)".
const SolverMethodInfo& requireSolverMethod(const std::string& name, const std::string& field = "solver.method");
// "analytic2, transpose, ..." for messages and help.
std::string solverMethodNames();
// SolverOptions{} with `method` and the method's own defaults.
SolverOptions defaultSolverOptions(const std::string& method);
// Throws InvalidInput "<field>.<name>: ..." for an unknown method or a value outside a parameter's range: what the
// options say on their own, checked where a solver section is read.
void checkSolverOptions(const SolverOptions& options, const std::string& field);
// The same ("solver.<name>: ..."), and per-joint lists against the model: a wrong-length one or a bad rest pose.
void checkSolverOptions(const SolverOptions& options, const Model& model);

}  // namespace ikplay
