// Every parameter of the `solver` section, once: its key, label, one-line doc, range and slider. Defaults are
// SolverOptions' member initialisers (solver_types.hpp) or a method's own (its `defaults`).
#include <limits>

#include "ikplay/limits.hpp"
#include "ikplay/solvers/solver_method.hpp"

namespace ikplay {
namespace {

constexpr double kBig = 1e9;  // kMaxMagnitude: larger values are unit mistakes

using O = SolverOptions;

const std::vector<SolverParameter> kParameters = {
    {"positionTolerance", "position tolerance", "Converged when every position goal is this close (scene units).",
     &O::positionTolerance, 0.0, kBig, true, 1e-8, 1e-2, 1e-8},
    {"orientationTolerance", "orientation tolerance (rad)",
     "Converged when every orientation goal is within this angle (radians).", &O::orientationTolerance, 0.0, kBig, true,
     1e-8, 1e-2, 1e-8},
    {"maxIterations", "max iterations", "The iteration limit of one solve.", &O::maxIterations, 1, kMaxIterations,
     false, 1, 2000, 1},
    {"timeBudgetMs", "time budget ms (0: none)", "Stop after this many milliseconds of solving; 0: no limit.",
     &O::timeBudgetMs, 0.0, kBig, false, 0, 50, 1},
    {"damping", "damping \u03bb",
     "dls: the damping \u03bb (adaptive: its largest value). lm: the initial \u03bc relative to max diag(J\u1d40J).",
     &O::damping, 0.0, kBig, false, 0, 2, 0.001},
    {"warmStartDamping", "warm-start damping \u03bc\u2080",
     "lm: the initial \u03bc relative to max diag(J\u1d40J) when the start pose comes with the goals (a target "
     "followed from the last answer: setTargets keeping the pose, solveMany's starts and warmStart): believed close, "
     "so Madsen, Nielsen and Tingleff's \u03c4 = 1e-3; damping is the initial \u03bc of every other start.",
     &O::warmStartDamping, 0.0, kBig, false, 0, 2, 0.001},
    {"adaptiveDamping", "adaptive \u03bb",
     "dls: \u03bb\u00b2 = damping\u00b2 (1 \u2212 (\u03c3_min / threshold)\u00b2) below the threshold, 0 above, so "
     "damping acts only near a singularity.",
     &O::adaptiveDamping, 0, 1, false, 0, 1, 1},
    {"adaptiveThreshold", "adaptive threshold", "dls: the smallest singular value below which the damping acts.",
     &O::adaptiveThreshold, 0.0, kBig, true, 0.001, 1, 0.001},
    {"svdCutoff", "SVD cutoff", "Singular values below cutoff \u00d7 \u03c3_max count as zero.", &O::svdCutoff, 0.0,
     1.0, false, 0, 0.01, 1e-6},
    {"maxJointStep", "max joint step (0: off)",
     "The largest change of any joint value per iteration (a velocity step is scaled down, ccd caps each joint's "
     "turn; default π/4, Buss and Kim's γ_max, which keeps the pseudoinverse sane near singularities; ccd: 0.3); "
     "0: no clamp.",
     &O::maxJointStep, 0.0, kBig, false, 0, 1, 0.01},
    {"maxTargetDistance", "max target distance (−1: auto, 0: off)",
     "Each position error is clamped to this length before the step is solved (Buss's D_max: too big a step sends "
     "the effector to the wrong place); −1 (default): a quarter of the chain's reach; 0: no clamp.",
     &O::maxTargetDistance, 0.0, kBig, false, -1, 2, 0.01},
    {"stepSize", "Euler step h", "\u03b8 \u2190 \u03b8 + h \u03b8\u0307: the fraction of the solved step taken.",
     &O::stepSize, 0.0, 1e3, true, 0.01, 1, 0.01},
    {"nullspaceGains", "gain \u03b1",
     "Null-space bias z = \u03b1 (\u03b8_rest \u2212 \u03b8), added as (I \u2212 J\u207aJ) z: one gain for every "
     "joint or one per joint; 0: off.",
     &O::nullspaceGains, 0.0, kBig, false, 0, 1, 0.01},
    {"restPose", "rest pose \u03b8_rest", "The null-space bias' rest pose; empty: the middle of each joint's limits.",
     &O::restPose, -kBig, kBig, false, -3.14159, 3.14159, 0.01},
    {"limits", "joint limits",
     "off: ignored; clamp: every step clamped into the limits; nullspace: overshooting joints pushed back through "
     "the null space, then clamped.",
     &O::limits, 0, 2, false, 0, 2, 1},
    {"maxRestarts", "random restarts",
     "Restarts from a random pose within the limits after a stall: lm always, every other iterative method when a "
     "time budget is set.",
     &O::maxRestarts, 0, kMaxRestarts, false, 0, 200, 1},
    {"seed", "random seed", "The restarts' random generator (deterministic).", &O::seed, 0, 9007199254740991.0, false,
     0, 1000, 1},
    {"stallIterations", "stall window", "Progress is judged over windows of this many iterations.", &O::stallIterations,
     1, 1e9, false, 1, 100, 1},
    {"stallTolerance", "stall tolerance", "A window whose error falls by less than this fraction has stalled.",
     &O::stallTolerance, 0.0, 1.0, false, 0, 0.01, 1e-6},
    {"restartIterations", "restart window",
     "lm: restart when this many accepted trials lower the error by less than restartTolerance.", &O::restartIterations,
     1, 1e9, false, 1, 20, 1},
    {"restartTolerance", "restart tolerance",
     "lm: the fraction of error a restart window must remove (0.03: on PUMA 560 a window falling by 3-10 % was more "
     "often still bound for a solution than for a limit).",
     &O::restartTolerance, 0.0, 1.0, false, 0, 0.5, 0.01},
    {"trustRadius", "trust radius \u0394\u2080", "dogleg: the initial trust-region radius (joint units).",
     &O::trustRadius, 0.0, kBig, true, 0.01, 2, 0.01},
    {"settleTolerance", "settle tolerance",
     "With a null-space bias: converged once the goals are within tolerance and a step moves the joints by at most "
     "this much (the self-motion has settled).",
     &O::settleTolerance, 0.0, kBig, true, 1e-8, 1e-2, 1e-8},
    {"recordTrace", "record trace", "solve() records every iteration (pose, errors, step).", &O::recordTrace, 0, 1,
     false, 0, 1, 1},
};

const std::vector<const char*> kCommon = {"positionTolerance", "orientationTolerance", "maxIterations", "timeBudgetMs",
                                          "stallIterations",   "stallTolerance",       "recordTrace"};

}  // namespace

const std::vector<SolverParameter>& solverParameters() { return kParameters; }

const SolverParameter* findSolverParameter(const std::string& name) {
  for (const SolverParameter& parameter : kParameters) {
    if (name == parameter.name) return &parameter;
  }
  return nullptr;
}

const std::vector<const char*>& commonSolverParameters() { return kCommon; }

}  // namespace ikplay
