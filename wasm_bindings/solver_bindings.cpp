// Plain exports for IK: a solver over a loaded scene with the step-by-step API, its Jacobian, and benchmark sets.
// Texts come in as UTF-8 bytes in the heap; structured results go out through Output (js_interop.hpp) as JSON text or
// numbers.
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
#include "json_text.hpp"
#include "scene_model.hpp"

namespace ikplay::wasm {
namespace {

// Where a run stands, as step reports and solve results both say it (the members of an open object).
void outcomeJson(JsonText& json, SolveStatus status, const std::string& reason, double error, double closestError) {
  json.key("status").string(statusName(status));
  json.key("reason").string(reason);
  json.key("error").number(error);
  json.key("closestError").number(closestError);
}

void goalErrorsJson(JsonText& json, const Model& model, const std::vector<Goal>& goals,
                    const std::vector<GoalError>& errors) {
  json.open('[');
  for (size_t i = 0; i < errors.size() && i < goals.size(); ++i) {
    json.open('{');
    json.key("effector").string(model.effectors[goals[i].effector].name);
    json.key("position").number(errors[i].position);
    json.key("orientation").number(errors[i].orientation);
    json.close('}');
  }
  json.close(']');
}

// A step report, and the iteration-0 report: { status, reason, error, closestError, iteration, delta, stepNorm,
// damping, singularValues, atLimit, restarted, pose, errors }.
void stepReportJson(JsonText& json, const IkSolver& solver, const StepReport& r) {
  json.open('{');
  outcomeJson(json, r.status, r.reason, r.error, r.closestError);
  json.key("iteration").integer(r.iteration);
  json.key("delta").numbers(r.delta);
  json.key("stepNorm").number(r.stepNorm);
  json.key("damping").number(r.damping);
  json.key("singularValues").numbers(r.singularValues);
  json.key("atLimit").integers(r.jointsAtLimit);
  json.key("restarted").boolean(r.restarted);
  json.key("pose").numbers(solver.pose());
  goalErrorsJson(json.key("errors"), solver.model(), solver.goals(), r.errors);
  json.close('}');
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

}  // namespace

class SolverHandle {
 public:
  SolverHandle(const SceneModel& scene, const std::string& goalsJson, const std::string& optionsJson,
               const double* start, int startCount)
      : solver_(scene.model, parseGoals(scene.model, goalsJson), parseSolverOptions(optionsJson),
                startCount < 0 ? scene.model.defaultPose() : poseArgument(scene.model, start, startCount, "pose")) {}

  IkSolver& solver() { return solver_; }
  const IkSolver& solver() const { return solver_; }

  // Exactly one iteration, as a step report's JSON.
  void step() {
    const StepReport r = solver_.step();
    JsonText json(Output::text, &Output::numbers);
    stepReportJson(json, solver_, r);
  }

  // Where the solver stands without iterating: the iteration-0 point of a plot, on the same scale as the steps.
  void report() const {
    const StepReport r = solver_.report();
    JsonText json(Output::text, &Output::numbers);
    stepReportJson(json, solver_, r);
  }

  // The scratch area's address in the heap (bytes), with room for at least `size` doubles. Only this call and
  // solveInto move it; memory growth does not (JS reads it through the current HEAPF64).
  unsigned scratch(int size) {
    // Growing it can fail on a full heap: the CallError then says so, and the address is 0.
    return guarded("making room for packed targets", [&] {
      if (size > static_cast<int>(scratch_.size())) scratch_.resize(static_cast<size_t>(size));
      return static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(scratch_.data()));
    });
  }

  void resetToStart() {
    guarded([&] { solver_.reset(); });
  }

  // New targets: `count` packed in the scratch area (kGoalStride each). With keepPose the solver continues from where
  // it is (a target dragged while playing), else it goes back to its start pose, which is not changed either way; a
  // refused set changes nothing.
  void setGoalsPacked(int count, bool keepPose) {
    guarded([&] {
      if (count < 0 || static_cast<size_t>(count) * kGoalStride > scratch_.size()) {
        throw InvalidInput("targets: " + std::to_string(count) + " packed targets do not fit the scratch area");
      }
      // Unpacked into the same buffer every call: no allocation while the number of targets stays.
      packed_.resize(static_cast<size_t>(count));
      for (int i = 0; i < count; ++i) {
        const double* v = &scratch_[static_cast<size_t>(i) * kGoalStride];
        Goal& goal = packed_[static_cast<size_t>(i)];
        goal.effector = static_cast<int>(v[0]);
        const int flags = static_cast<int>(v[1]);
        goal.position = flags & kHasPosition ? std::optional<glm::dvec3>(glm::dvec3(v[2], v[3], v[4])) : std::nullopt;
        goal.orientation =
            flags & kHasQuaternion ? std::optional<glm::dquat>(glm::dquat(v[8], v[5], v[6], v[7])) : std::nullopt;
        goal.weight = v[9];
        goal.enabled = (flags & kEnabled) != 0;
      }
      // setGoals checks them as the JSON reader does ("targets[1].position: ...") and normalises the quaternions.
      if (keepPose) {
        solver_.setGoals(packed_, solver_.pose());
      } else {
        solver_.setGoals(packed_);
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
  const std::string& reasonText(int index) const {
    return index >= 0 && index < static_cast<int>(reasons_.size()) ? reasons_[static_cast<size_t>(index)]
                                                                   : solver_.reason();
  }

  // scene.solveMany: every target of the batch with this solver's method and options (batch_solve.hpp). Writes the
  // numbers [count, then the sizes of poses, statuses, errors, iterations, positionErrors, orientationErrors], then
  // those lists in that order.
  static void batchResults(const BatchResults& r) {
    std::vector<double>& out = Output::numbers;
    const size_t size = r.poses.size() + r.statuses.size() + r.errors.size() + r.iterations.size() +
                        r.positionErrors.size() + r.orientationErrors.size();
    out.reserve(7 + size);
    out.push_back(r.count);
    for (size_t n : {r.poses.size(), r.statuses.size(), r.errors.size(), r.iterations.size(), r.positionErrors.size(),
                     r.orientationErrors.size()}) {
      out.push_back(static_cast<double>(n));
    }
    out.insert(out.end(), r.poses.begin(), r.poses.end());
    for (SolveStatus s : r.statuses) out.push_back(static_cast<double>(s));
    out.insert(out.end(), r.errors.begin(), r.errors.end());
    out.insert(out.end(), r.iterations.begin(), r.iterations.end());
    out.insert(out.end(), r.positionErrors.begin(), r.positionErrors.end());
    out.insert(out.end(), r.orientationErrors.begin(), r.orientationErrors.end());
  }

  // The stacked Jacobian at the current pose with the inverse the method applies there in its current state.
  void jacobian() {
    const JacobianView view = jacobianView(solver_, data_, jacobian_);
    const TaskSpace& task = solver_.taskSpace();
    JsonText json(Output::text, &Output::numbers);
    json.open('{');
    json.key("rows").integer(view.rows);
    json.key("cols").integer(view.cols);
    json.key("data").numbers(view.data);
    json.key("rowLabels").strings(task.labels);
    json.key("planar").boolean(task.planar);
    json.key("space").string(task.description);
    json.key("inverse").numbers(view.inverse);
    json.key("inverseKind").string(view.inverseKind);
    json.key("singularValues")
        .numbers(
            std::vector<double>(view.singularValues.data(), view.singularValues.data() + view.singularValues.size()));
    json.key("manipulability").number(view.manipulability);
    json.key("condition").number(view.condition);
    json.key("ellipsoid");
    if (view.ellipsoid) {
      const JacobianView::Ellipsoid& e = *view.ellipsoid;
      const glm::dvec3& r = e.shape.radii;
      const glm::dmat3& a = e.shape.axes;
      json.open('{');
      json.key("effector").string(solver_.model().effectors[e.effector].name);
      json.key("center").numbers(std::initializer_list<double>{e.center.x, e.center.y, e.center.z});
      json.key("radii").numbers(std::initializer_list<double>{r.x, r.y, r.z});
      json.key("axes").numbers(
          std::initializer_list<double>{a[0].x, a[0].y, a[0].z, a[1].x, a[1].y, a[1].z, a[2].x, a[2].y, a[2].z});
      json.close('}');
    } else {
      json.null();
    }
    json.close('}');
  }

  // [{ iteration, error, stepNorm, pose, errors }], every iteration so far.
  void trace() const {
    JsonText json(Output::text, &Output::numbers);
    json.open('[');
    for (const TraceEntry& t : solver_.trace()) {
      json.open('{');
      json.key("iteration").integer(t.iteration);
      json.key("error").number(t.error);
      json.key("stepNorm").number(t.stepNorm);
      json.key("pose").numbers(t.pose);
      goalErrorsJson(json.key("errors"), solver_.model(), solver_.goals(), t.errors);
      json.close('}');
    }
    json.close(']');
  }

  // The current errors per goal: [{ effector, position, orientation }].
  void errors() const {
    JsonText json(Output::text);
    goalErrorsJson(json, solver_.model(), solver_.goals(), solver_.errors());
  }

 private:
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
  std::vector<Goal> packed_;  // setGoalsPacked's goals
  std::vector<std::string> reasons_;
  KinematicsData data_;
  Eigen::MatrixXd jacobian_;
};

}  // namespace ikplay::wasm

using namespace ikplay;
using namespace ikplay::wasm;

namespace {

// A text from JS: its UTF-8 bytes at `text` (none when `length` is 0).
std::string textArgument(const char* text, int length) {
  return length > 0 ? std::string(text, static_cast<size_t>(length)) : std::string();
}

}  // namespace

extern "C" {

// nullptr and the CallError when the solver is refused. `start` is the start pose, or none when `startCount` is -1
// (the scene's default pose).
EMSCRIPTEN_KEEPALIVE SolverHandle* ikplay_solver_create(const SceneModel* scene, const char* goals, int goalsLength,
                                                        const char* options, int optionsLength, const double* start,
                                                        int startCount) {
  return guarded("building the solver", [&] {
    return new SolverHandle(*scene, textArgument(goals, goalsLength), textArgument(options, optionsLength), start,
                            startCount);
  });
}

EMSCRIPTEN_KEEPALIVE void ikplay_solver_delete(SolverHandle* solver) { delete solver; }

EMSCRIPTEN_KEEPALIVE void ikplay_solver_step(SolverHandle* solver) {
  output("answering the call", [&] { solver->step(); });
}

EMSCRIPTEN_KEEPALIVE void ikplay_solver_report(const SolverHandle* solver) {
  output("reporting", [&] { solver->report(); });
}

EMSCRIPTEN_KEEPALIVE unsigned ikplay_solver_scratch(SolverHandle* solver, int size) { return solver->scratch(size); }

// Back to `pose`, which becomes the start.
EMSCRIPTEN_KEEPALIVE void ikplay_solver_reset_to(SolverHandle* solver, const double* pose, int count) {
  guarded([&] { solver->solver().reset(poseArgument(solver->solver().model(), pose, count, "pose")); });
}

EMSCRIPTEN_KEEPALIVE void ikplay_solver_reason_text(const SolverHandle* solver, int index) {
  output("answering the call", [&] { Output::text = solver->reasonText(index); });
}

// The batch's lists: `effectors` (their indices, as doubles), `positions`, and `quaternions` and `starts` unless their
// count is -1.
EMSCRIPTEN_KEEPALIVE void ikplay_solver_solve_many(SolverHandle* solver, const double* effectors, int effectorCount,
                                                   const double* positions, int positionCount,
                                                   const double* quaternions, int quaternionCount, const double* starts,
                                                   int startCount, int warmStart) {
  output("answering the call", [&] {
    BatchTargets batch;
    batch.effectors.assign(effectors, effectors + std::max(effectorCount, 0));
    batch.positions = numbersArgument(positions, positionCount);
    if (quaternionCount >= 0) batch.quaternions = numbersArgument(quaternions, quaternionCount);
    if (startCount >= 0) batch.starts = numbersArgument(starts, startCount);
    batch.warmStart = warmStart != 0;
    SolverHandle::batchResults(solveBatch(solver->solver(), batch));
  });
}

EMSCRIPTEN_KEEPALIVE void ikplay_solver_pose(const SolverHandle* solver) {
  output("answering the call", [&] { Output::numbers = solver->solver().pose(); });
}

// The status' value: an index into ikplay_status_names.
EMSCRIPTEN_KEEPALIVE int ikplay_solver_status(const SolverHandle* solver) {
  return static_cast<int>(solver->solver().status());
}

EMSCRIPTEN_KEEPALIVE int ikplay_solver_iteration(const SolverHandle* solver) { return solver->solver().iteration(); }

EMSCRIPTEN_KEEPALIVE void ikplay_solver_errors(const SolverHandle* solver) {
  output("answering the call", [&] { solver->errors(); });
}

EMSCRIPTEN_KEEPALIVE void ikplay_solver_jacobian(SolverHandle* solver) {
  output("answering the call", [&] { solver->jacobian(); });
}

EMSCRIPTEN_KEEPALIVE void ikplay_solver_trace(const SolverHandle* solver) {
  output("copying the trace", [&] { solver->trace(); });
}

// `ikplay bench`: runs a whole set in the module, so the per-target times are WebAssembly times. The solver is the
// set's scene.solver section (the command line writes --solver into it). Writes { "summary": ..., "solutions": ... }
// with the core's two texts as they are.
EMSCRIPTEN_KEEPALIVE void ikplay_run_benchmark(const char* text, int length) {
  output("answering the call", [&] {
    const BenchmarkSet set = parseBenchmarkSet(textArgument(text, length));
    const SolverOptions options = parseSolverOptions(set.scene.solverJson.empty() ? "{}" : set.scene.solverJson);
    const std::vector<BenchmarkSolution> solutions = runBenchmarkSet(set, options);
    const std::string summary = benchmarkSummaryJson(summarizeBenchmark(options.method, solutions));
    const std::string written = benchmarkSolutionsJson(solutions);
    std::string& out = Output::text;
    out.reserve(summary.size() + written.size() + 27);
    out += "{\"summary\":";
    out += summary;
    out += ",\"solutions\":";
    out += written;
    out += '}';
  });
}

// The status names indexed by the status' value: the codes solveInto and solveMany write.
EMSCRIPTEN_KEEPALIVE void ikplay_status_names() {
  output("answering the call", [&] {
    std::vector<std::string> names(std::size(kSolveStatusNames));
    for (const auto& [status, name] : kSolveStatusNames) names.at(static_cast<size_t>(status)) = name;
    JsonText(Output::text).strings(names);
  });
}

EMSCRIPTEN_KEEPALIVE void ikplay_solver_methods() {
  output("answering the call", [&] { Output::text = solverMethodsJson(); });
}

EMSCRIPTEN_KEEPALIVE void ikplay_default_solver_options() {
  output("answering the call", [&] { Output::text = writeSolverOptions(SolverOptions{}); });
}

// The three calls a solve loop makes per target (setTargets, reset, solve): no output, their results in the solver's
// scratch area (issue 11's goal: at most 3 µs beside the solve). A failed call raises CallError as every guarded call
// does; JS reads the flag after.
EMSCRIPTEN_KEEPALIVE void ikplay_solver_set_goals_packed(SolverHandle* solver, int count, int keepPose) {
  solver->setGoalsPacked(count, keepPose != 0);
}
EMSCRIPTEN_KEEPALIVE void ikplay_solver_reset(SolverHandle* solver) { solver->resetToStart(); }
EMSCRIPTEN_KEEPALIVE unsigned ikplay_solver_solve_into(SolverHandle* solver) { return solver->solveInto(); }
}
