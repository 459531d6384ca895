// The registry of IK methods: one line per method (each declared in its own file), and what is read off the table
// for every method alike: names, defaults and the options' ranges.
#include <cmath>
#include <type_traits>

#include "ikplay/number_text.hpp"
#include "ikplay/solvers/solver_method.hpp"

namespace ikplay {

extern const SolverMethodInfo kAnalyticTwoLinkMethod;
extern const SolverMethodInfo kJacobianTransposeMethod;
extern const SolverMethodInfo kPseudoinverseLuMethod;
extern const SolverMethodInfo kPseudoinverseSvdMethod;
extern const SolverMethodInfo kDampedLeastSquaresMethod;
extern const SolverMethodInfo kSelectivelyDampedMethod;
extern const SolverMethodInfo kLevenbergMarquardtMethod;
extern const SolverMethodInfo kDoglegMethod;
extern const SolverMethodInfo kCyclicCoordinateDescentMethod;
extern const SolverMethodInfo kFabrikMethod;

const std::vector<const SolverMethodInfo*>& solverMethods() {
  // A function-local table: the methods are globals of other files, so they must be read after their construction.
  static const std::vector<const SolverMethodInfo*> methods = {
      &kAnalyticTwoLinkMethod,         &kJacobianTransposeMethod,
      &kPseudoinverseLuMethod,         &kPseudoinverseSvdMethod,
      &kDampedLeastSquaresMethod,      &kSelectivelyDampedMethod,
      &kLevenbergMarquardtMethod,      &kDoglegMethod,
      &kCyclicCoordinateDescentMethod, &kFabrikMethod,
  };
  return methods;
}

const SolverMethodInfo* findSolverMethod(const std::string& name) {
  for (const SolverMethodInfo* method : solverMethods()) {
    if (name == method->name) return method;
  }
  return nullptr;
}

std::string solverMethodNames() {
  std::string names;
  for (const SolverMethodInfo* method : solverMethods())
    names += (names.empty() ? "" : ", ") + std::string(method->name);
  return names;
}

const SolverMethodInfo& requireSolverMethod(const std::string& name, const std::string& field) {
  const SolverMethodInfo* method = findSolverMethod(name);
  if (!method) throw InvalidInput(field + ": unknown solver \"" + name + "\" (allowed: " + solverMethodNames() + ")");
  return *method;
}

namespace {

// Writes a number into whatever member type the parameter has (the method defaults are numbers).
struct AssignNumber {
  SolverOptions& options;
  double value;
  void operator()(double SolverOptions::*m) const { options.*m = value; }
  void operator()(int SolverOptions::*m) const { options.*m = static_cast<int>(value); }
  void operator()(bool SolverOptions::*m) const { options.*m = value != 0.0; }
  void operator()(LimitsMode SolverOptions::*m) const { options.*m = static_cast<LimitsMode>(static_cast<int>(value)); }
  void operator()(std::uint64_t SolverOptions::*m) const { options.*m = static_cast<std::uint64_t>(value); }
  void operator()(std::vector<double> SolverOptions::*m) const { options.*m = {value}; }
};

void checkRange(const SolverParameter& p, double value, const std::string& field) {
  const bool above = p.positive ? value > p.min : value >= p.min;
  if (!std::isfinite(value) || !above || value > p.max) {
    throw InvalidInput(field + ": must be a finite number " + (p.positive ? "> " : ">= ") + numberText(p.min, 12) +
                       " and <= " + numberText(p.max, 12));
  }
}

struct CheckMember {
  const SolverOptions& options;
  const SolverParameter& parameter;
  std::string field;
  void operator()(double SolverOptions::*m) const { checkRange(parameter, options.*m, field); }
  void operator()(int SolverOptions::*m) const { checkRange(parameter, options.*m, field); }
  void operator()(bool SolverOptions::*) const {}
  void operator()(LimitsMode SolverOptions::*) const {}
  void operator()(std::uint64_t SolverOptions::*m) const {
    checkRange(parameter, static_cast<double>(options.*m), field);
  }
  void operator()(std::vector<double> SolverOptions::*m) const {
    const std::vector<double>& values = options.*m;
    for (size_t i = 0; i < values.size(); ++i) checkRange(parameter, values[i], field + "[" + std::to_string(i) + "]");
  }
};

}  // namespace

SolverOptions defaultSolverOptions(const std::string& method) {
  SolverOptions options;
  options.method = method;
  for (const auto& [name, value] : requireSolverMethod(method).defaults) {
    std::visit(AssignNumber{options, value}, findSolverParameter(name)->member);
  }
  return options;
}

void checkSolverOptions(const SolverOptions& options, const std::string& field) {
  requireSolverMethod(options.method, field + ".method");
  for (const SolverParameter& parameter : solverParameters()) {
    // maxTargetDistance -1 is "automatic" (a quarter of the chain's reach).
    if (std::string(parameter.name) == "maxTargetDistance" && options.maxTargetDistance == -1.0) continue;
    std::visit(CheckMember{options, parameter, field + "." + parameter.name}, parameter.member);
  }
}

void checkSolverOptions(const SolverOptions& options, const Model& model) {
  checkSolverOptions(options, "solver");
  const size_t dof = static_cast<size_t>(model.dof());
  if (options.nullspaceGains.size() > 1 && options.nullspaceGains.size() != dof) {
    throw InvalidInput("solver.nullspaceGains: must be one number or one per joint (" + std::to_string(dof) + ")");
  }
  if (!options.restPose.empty()) model.checkPose(options.restPose, "solver.restPose");
}

}  // namespace ikplay
