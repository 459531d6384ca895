// embind layer for the error channel (js_interop.hpp, CallError) and the heap figures leak tests read.
#include <emscripten/bind.h>
#include <emscripten/heap.h>
#include <malloc.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "js_interop.hpp"

namespace ikplay::wasm {

void MemoryReserve::refill() noexcept { block = std::malloc(kBytes); }

namespace {

// Called by operator new when malloc fails: gives the reserve back, so that throwing, unwinding and the message
// have room, and fails the allocation (it is not retried: the reserve is for the failure's own work).
void releaseReserveAndFail() {
  std::free(MemoryReserve::block);
  MemoryReserve::block = nullptr;
  throw std::bad_alloc();
}

const bool kReserveTaken = [] {
  MemoryReserve::refill();
  std::set_new_handler(releaseReserveAndFail);
  return true;
}();

}  // namespace

void raiseOutOfMemory(const char* what) noexcept {
  const size_t mib = emscripten_get_heap_size() >> 20;
  const int size = std::snprintf(CallError::block.text, sizeof CallError::block.text,
                                 "out of memory while %s (the module's heap is %zu MiB and could not grow; README, "
                                 "\"Reliability\", lists the limits of one request)",
                                 what, mib);
  CallError::block.length = std::min(size, static_cast<int>(sizeof CallError::block.text) - 1);
  CallError::block.pending = 1;
}

void raiseInternalError(const char* what) noexcept {
  const int size = std::snprintf(CallError::block.text, sizeof CallError::block.text, "internal error while %s", what);
  CallError::block.length = std::min(size, static_cast<int>(sizeof CallError::block.text) - 1);
  CallError::block.pending = 1;
}

EMSCRIPTEN_BINDINGS(ikplay_call_error) {
  // The block's byte address (CallError::Block): JS reads the flag from HEAP32 after every call, and the message from
  // HEAPU8 when it is set, without a call of its own.
  emscripten::function(
      "callErrorBlock", +[] { return static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(&CallError::block)); });
  // Bytes malloc has handed out and not had back: flat over repeated failed calls when nothing leaks.
  emscripten::function(
      "heapBytes", +[] { return static_cast<double>(mallinfo().uordblks); });
}

}  // namespace ikplay::wasm
