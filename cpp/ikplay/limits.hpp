// What one request may ask of the library. Every input above these is refused where it is read, naming the field,
// so that the memory and the work of one call stay bounded (README, "Reliability"): a page or a command line cannot
// exhaust the WebAssembly heap (2 GiB) or hang on input it accepted.
#pragma once

#include <cstddef>

namespace ikplay {

// A document's text (a scene, a targets or solver section, a benchmark set): far above any real robot (a
// 100,000-link chain is about 15 MB), below what a parse tree of it could make of the heap.
constexpr std::size_t kMaxDocumentBytes = 32u << 20;
// Entries of a scene's `links` or `dh.joints` (a declared spherical joint is built as three links).
constexpr int kMaxLinks = 100000;
constexpr int kMaxEffectors = 1000;
// Targets of one problem: the stacked Jacobian has at most 6 rows per target.
constexpr int kMaxTargets = 100;
// The largest maxIterations and maxRestarts the solver section takes.
constexpr int kMaxIterations = 1000000;
constexpr int kMaxRestarts = 100000;
// One solve() stops at this (status timeout) whatever its timeBudgetMs, 0 (no budget) included.
constexpr double kMaxSolveMs = 60000.0;
// Numbers a recorded trace may hold (each iteration: the pose, its step and two errors per goal), 32 MB; a solve that
// fills it stops with status max-iterations and says so.
constexpr std::size_t kMaxTraceValues = 4000000;

}  // namespace ikplay
