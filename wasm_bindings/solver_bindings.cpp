// embind layer for IK: a solver over a loaded scene with the step-by-step API, its Jacobian, and benchmark sets.
#include <emscripten/bind.h>
#include <emscripten/emscripten.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "ikplay/benchmark_set.hpp"
#include "ikplay/goals_json.hpp"
#include "ikplay/solvers/batch_solve.hpp"
#include "ikplay/solvers/ik_solver.hpp"
#include "ikplay/solvers/jacobian_view.hpp"
#include "js_interop.hpp"
#include "scene_model.hpp"

namespace ikplay::wasm {
namespace {

using emscripten::val;

template <typename Vector>
val toFloat64(const Vector& v) {
  return toFloat64Array(v.data(), static_cast<size_t>(v.size()));
}

// Where a run stands, as step reports and solve results both say it.
val outcomeToJs(SolveStatus status, const std::string& reason, double error, double closestError) {
  val out = val::object();
  out.set("status", std::string(statusName(status)));
  out.set("reason", reason);
  out.set("error", error);
  out.set("closestError", closestError);
  return out;
}

// The fields a step report and the iteration-0 report share.
val stepReportToJs(const IkSolver& solver, const StepReport& r) {
  val out = outcomeToJs(r.status, r.reason, r.error, r.closestError);
  out.set("iteration", r.iteration);
  out.set("delta", toFloat64Array(r.delta));
  out.set("stepNorm", r.stepNorm);
  out.set("damping", r.damping);
  out.set("singularValues", toFloat64Array(r.singularValues));
  out.set("atLimit", toInt32Array(r.jointsAtLimit));
  out.set("restarted", r.restarted);
  out.set("pose", toFloat64Array(solver.pose()));
  return out;
}

val goalErrorsToJs(const Model& model, const std::vector<Goal>& goals, const std::vector<GoalError>& errors) {
  val out = val::array();
  for (size_t i = 0; i < errors.size() && i < goals.size(); ++i) {
    val e = val::object();
    e.set("effector", model.effectors[goals[i].effector].name);
    e.set("position", errors[i].position);
    e.set("orientation", errors[i].orientation);
    out.call<void>("push", e);
  }
  return out;
}

// The packed layouts of the scratch area that JS writes targets into and reads results from (ikplay.mjs mirrors them):
// a target is kGoalStride doubles [effector, flags, px, py, pz, qx, qy, qz, qw, weight].
constexpr int kGoalStride = 10;
enum GoalFlags { kHasPosition = 1, kHasQuaternion = 2, kEnabled = 4 };
// A solve writes kResultHeader doubles [status, reason index, iterations, restarts, error, closestError, goals,
// solutions, has nearestReachable], then pose and lastPose (dof each), per goal [effector, position error, orientation
// error], the solutions (dof each) and nearestReachable (3).
constexpr int kResultHeader = 9;
// Distinct reason texts kept for JS to look up by index; past this a reason crosses as text (index -1).
constexpr size_t kMaxReasons = 256;

val batchResultsToJs(const BatchResults& r) {
  std::vector<std::uint8_t> statuses;
  statuses.reserve(r.statuses.size());
  for (SolveStatus s : r.statuses) statuses.push_back(static_cast<std::uint8_t>(s));
  val out = val::object();
  out.set("count", r.count);
  out.set("poses", toFloat64Array(r.poses));
  out.set("statuses", toUint8Array(statuses));
  out.set("errors", toFloat64Array(r.errors));
  out.set("iterations", toInt32Array(r.iterations));
  out.set("positionErrors", toFloat64Array(r.positionErrors));
  out.set("orientationErrors", toFloat64Array(r.orientationErrors));
  return out;
}

}  // namespace

class SolverHandle {
 public:
  SolverHandle(const SceneModel& scene, const std::string& goalsJson, const std::string& optionsJson, const val& start)
      : solver_(scene.model, parseGoals(scene.model, goalsJson), parseSolverOptions(optionsJson),
                start.isUndefined() ? scene.model.defaultPose() : poseArgument(scene.model, start, "pose")) {}

  // What JS `new` calls; see SceneModel::create.
  static SolverHandle* create(const SceneModel& scene, const std::string& goalsJson, const std::string& optionsJson,
                              const val& start) {
    return guarded("building the solver", [&] { return new SolverHandle(scene, goalsJson, optionsJson, start); });
  }

  val step() {
    return guarded([&] {
      const StepReport r = solver_.step();
      val out = stepReportToJs(solver_, r);
      out.set("errors", goalErrorsToJs(solver_.model(), solver_.goals(), r.errors));
      return out;
    });
  }

  // Where the solver stands without iterating: the iteration-0 point of a plot, on the same scale as the steps.
  val report() const {
    return guarded("reporting", [&] {
      const StepReport r = solver_.report();
      val out = stepReportToJs(solver_, r);
      out.set("errors", goalErrorsToJs(solver_.model(), solver_.goals(), r.errors));
      return out;
    });
  }

  val solve() {
    return guarded("solving", [&] {
      const SolveResult r = solver_.solve();
      val out = outcomeToJs(r.status, r.reason, r.error, r.closestError);
      out.set("iterations", r.iterations);
      out.set("restarts", r.restarts);
      out.set("errors", goalErrorsToJs(solver_.model(), solver_.goals(), r.errors));
      for (const auto& [key, pose] :
           {std::pair{"pose", &r.pose}, {"closestPose", &r.closestPose}, {"lastPose", &r.lastPose}}) {
        out.set(key, toFloat64Array(*pose));
      }
      val solutions = val::array();
      for (const auto& s : r.solutions) solutions.call<void>("push", toFloat64Array(s));
      out.set("solutions", solutions);
      if (!r.nearestReachable.empty()) out.set("nearestReachable", toFloat64Array(r.nearestReachable));
      return out;
    });
  }

  void reset(const val& start) {
    guarded([&] {
      if (start.isUndefined()) {
        solver_.reset();
      } else {
        solver_.reset(poseArgument(solver_.model(), start, "pose"));
      }
    });
  }

  void resetToStart() {
    guarded([&] { solver_.reset(); });
  }

  // This object's address, for the plain exports below (JS keeps it beside the handle).
  unsigned address() const { return static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(this)); }

  // The scratch area's address in the heap (bytes), with room for at least `size` doubles. Only this call and
  // solveInto move it; memory growth does not (JS reads it through the current HEAPF64).
  unsigned scratch(int size) {
    // Growing it can fail on a full heap: an exception thrown through embind would reach JS as a bare number.
    return guarded("making room for packed targets", [&] {
      if (size > static_cast<int>(scratch_.size())) scratch_.resize(static_cast<size_t>(size));
      return static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(scratch_.data()));
    });
  }

  // New targets: `count` packed in the scratch area (kGoalStride each). With keepPose the solver continues from where
  // it is (a target dragged while playing), else it goes back to its start pose, which is not changed either way; a
  // refused set changes nothing.
  void setGoalsPacked(int count, bool keepPose) {
    guarded([&] {
      if (count < 0 || static_cast<size_t>(count) * kGoalStride > scratch_.size()) {
        throw InvalidInput("targets: " + std::to_string(count) + " packed targets do not fit the scratch area");
      }
      std::vector<Goal> goals(static_cast<size_t>(count));
      for (int i = 0; i < count; ++i) {
        const double* v = &scratch_[static_cast<size_t>(i) * kGoalStride];
        Goal& goal = goals[static_cast<size_t>(i)];
        goal.effector = static_cast<int>(v[0]);
        const int flags = static_cast<int>(v[1]);
        if (flags & kHasPosition) goal.position = glm::dvec3(v[2], v[3], v[4]);
        if (flags & kHasQuaternion) goal.orientation = glm::dquat(v[8], v[5], v[6], v[7]);
        goal.weight = v[9];
        goal.enabled = (flags & kEnabled) != 0;
      }
      // setGoals checks them as the JSON reader does ("targets[1].position: ...") and normalises the quaternions.
      if (keepPose) {
        solver_.setGoals(std::move(goals), solver_.pose());
      } else {
        solver_.setGoals(std::move(goals));
      }
    });
  }

  // solve() with its result packed into the scratch area (layout above): one crossing, no JS objects made here.
  // Returns the scratch area's address, which growing it for this result may have moved.
  unsigned solveInto() {
    return guarded([&] {
      const SolveResult r = solver_.solve();
      const size_t dof = r.pose.size();
      const size_t goals = r.errors.size();
      const size_t size = kResultHeader + 2 * dof + 3 * goals + r.solutions.size() * dof + r.nearestReachable.size();
      if (size > scratch_.size()) scratch_.resize(size);
      double* out = scratch_.data();
      const std::vector<Goal>& goalList = solver_.goals();
      *out++ = static_cast<double>(r.status);
      *out++ = reasonIndex(r.reason);
      *out++ = r.iterations;
      *out++ = r.restarts;
      *out++ = r.error;
      *out++ = r.closestError;
      *out++ = static_cast<double>(goals);
      *out++ = static_cast<double>(r.solutions.size());
      *out++ = r.nearestReachable.empty() ? 0.0 : 1.0;
      out = std::copy(r.pose.begin(), r.pose.end(), out);
      out = std::copy(r.lastPose.begin(), r.lastPose.end(), out);
      for (size_t g = 0; g < goals; ++g) {
        *out++ = g < goalList.size() ? goalList[g].effector : 0;
        *out++ = r.errors[g].position;
        *out++ = r.errors[g].orientation;
      }
      for (const std::vector<double>& s : r.solutions) out = std::copy(s.begin(), s.end(), out);
      std::copy(r.nearestReachable.begin(), r.nearestReachable.end(), out);
      return static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(scratch_.data()));
    });
  }

  // The text of a reason index that solveInto wrote; -1 (too many distinct reasons) reads the last solve's reason.
  std::string reasonText(int index) const {
    return index >= 0 && index < static_cast<int>(reasons_.size()) ? reasons_[static_cast<size_t>(index)]
                                                                   : solver_.reason();
  }

  // scene.solveMany: every target of the batch with this solver's method and options (batch_solve.hpp).
  val solveMany(const val& effectors, const val& positions, const val& quaternions, const val& starts, bool warmStart) {
    return guarded([&] {
      BatchTargets batch;
      batch.effectors = emscripten::convertJSArrayToNumberVector<int>(effectors);
      batch.positions = emscripten::convertJSArrayToNumberVector<double>(positions);
      if (!quaternions.isUndefined()) batch.quaternions = emscripten::convertJSArrayToNumberVector<double>(quaternions);
      if (!starts.isUndefined()) batch.starts = emscripten::convertJSArrayToNumberVector<double>(starts);
      batch.warmStart = warmStart;
      return batchResultsToJs(solveBatch(solver_, batch));
    });
  }

  val pose() const { return toFloat64Array(solver_.pose()); }
  std::string status() const { return statusName(solver_.status()); }
  int iteration() const { return solver_.iteration(); }
  val errors() const { return goalErrorsToJs(solver_.model(), solver_.goals(), solver_.errors()); }

  // The stacked Jacobian at the current pose with the inverse the method applies there in its current state.
  val jacobian() {
    return guarded([&] {
      const JacobianView view = jacobianView(solver_, data_, jacobian_);
      const TaskSpace& task = solver_.taskSpace();
      val out = val::object();
      out.set("rows", view.rows);
      out.set("cols", view.cols);
      out.set("data", toFloat64Array(view.data));
      out.set("rowLabels", toStringArray(task.labels));
      out.set("planar", task.planar);
      out.set("space", task.description);
      out.set("inverse", toFloat64Array(view.inverse));
      out.set("inverseKind", view.inverseKind);
      out.set("singularValues", toFloat64(view.singularValues));
      out.set("manipulability", view.manipulability);
      out.set("condition", view.condition);
      out.set("ellipsoid", view.ellipsoid ? ellipsoidToJs(*view.ellipsoid) : val::null());
      return out;
    });
  }

  val trace() const {
    return guarded("copying the trace", [&] {
      val out = val::array();
      for (const TraceEntry& t : solver_.trace()) {
        val e = val::object();
        e.set("iteration", t.iteration);
        e.set("error", t.error);
        e.set("stepNorm", t.stepNorm);
        e.set("pose", toFloat64Array(t.pose));
        e.set("errors", goalErrorsToJs(solver_.model(), solver_.goals(), t.errors));
        out.call<void>("push", e);
      }
      return out;
    });
  }

 private:
  val ellipsoidToJs(const JacobianView::Ellipsoid& e) const {
    const glm::dvec3& r = e.shape.radii;
    const glm::dmat3& a = e.shape.axes;
    val out = val::object();
    out.set("effector", solver_.model().effectors[e.effector].name);
    out.set("center", toFloat64Array({e.center.x, e.center.y, e.center.z}));
    out.set("radii", toFloat64Array({r.x, r.y, r.z}));
    out.set("axes", toFloat64Array({a[0].x, a[0].y, a[0].z, a[1].x, a[1].y, a[1].z, a[2].x, a[2].y, a[2].z}));
    return out;
  }

  double reasonIndex(const std::string& reason) {
    for (size_t i = 0; i < reasons_.size(); ++i) {
      if (reasons_[i] == reason) return static_cast<double>(i);
    }
    if (reasons_.size() >= kMaxReasons) return -1.0;
    reasons_.push_back(reason);
    return static_cast<double>(reasons_.size() - 1);
  }

  LiveObject live_;
  IkSolver solver_;
  std::vector<double> scratch_;
  std::vector<std::string> reasons_;
  KinematicsData data_;
  Eigen::MatrixXd jacobian_;
};

// `ikplay bench`: runs a whole set in the module, so the per-target times are WebAssembly times. The solver is the
// set's scene.solver section (the command line writes --solver into it).
val runBenchmark(const std::string& setJson) {
  return guarded([&] {
    const BenchmarkSet set = parseBenchmarkSet(setJson);
    const SolverOptions options = parseSolverOptions(set.scene.solverJson.empty() ? "{}" : set.scene.solverJson);
    const std::vector<BenchmarkSolution> solutions = runBenchmarkSet(set, options);
    val out = val::object();
    out.set("summary", benchmarkSummaryJson(summarizeBenchmark(options.method, solutions)));
    out.set("solutions", benchmarkSolutionsJson(solutions));
    return out;
  });
}

EMSCRIPTEN_BINDINGS(ikplay_solver) {
  emscripten::class_<SolverHandle>("SolverHandle")
      .constructor(&SolverHandle::create, emscripten::allow_raw_pointers())
      .function("step", &SolverHandle::step)
      .function("report", &SolverHandle::report)
      .function("solve", &SolverHandle::solve)
      .function("reset", &SolverHandle::reset)
      .function("scratch", &SolverHandle::scratch)
      .function("address", &SolverHandle::address)
      .function("reasonText", &SolverHandle::reasonText)
      .function("solveMany", &SolverHandle::solveMany)
      .function("pose", &SolverHandle::pose)
      .function("status", &SolverHandle::status)
      .function("iteration", &SolverHandle::iteration)
      .function("errors", &SolverHandle::errors)
      .function("jacobian", &SolverHandle::jacobian)
      .function("trace", &SolverHandle::trace);
  emscripten::function("runBenchmark", &runBenchmark);
  emscripten::function(
      "statusNames", +[] {
        // Indexed by the status' value: the codes solveInto and solveMany write.
        std::vector<std::string> names(std::size(kSolveStatusNames));
        for (const auto& [status, name] : kSolveStatusNames) names.at(static_cast<size_t>(status)) = name;
        return toStringArray(names);
      });
  emscripten::function(
      "solverMethods", +[] { return solverMethodsJson(); });
  emscripten::function(
      "defaultSolverOptions", +[] { return writeSolverOptions(SolverOptions{}); });
}

}  // namespace ikplay::wasm

// The three calls a solve loop makes per target (setTargets, reset, solve) as plain WebAssembly exports: without eval
// (-sDYNAMIC_EXECUTION=0, for the page's CSP) embind's generic invoker converts `this` and each argument through
// closures, about 0.4 µs a call in Node, more than the rest of the JS face's work per target (issue 11's goal: at
// most 3 µs beside the solve). A failed call raises CallError as every guarded call does; JS reads the flag after.
using ikplay::wasm::SolverHandle;
extern "C" {
EMSCRIPTEN_KEEPALIVE void ikplay_solver_set_goals_packed(SolverHandle* solver, int count, int keepPose) {
  solver->setGoalsPacked(count, keepPose != 0);
}
EMSCRIPTEN_KEEPALIVE void ikplay_solver_reset(SolverHandle* solver) { solver->resetToStart(); }
EMSCRIPTEN_KEEPALIVE unsigned ikplay_solver_solve_into(SolverHandle* solver) { return solver->solveInto(); }
}
