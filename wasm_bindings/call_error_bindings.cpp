// The error channel (js_interop.hpp, CallError), the output block structured results wait in, and the figures leak
// tests read, as plain exports.
#include <emscripten/emscripten.h>
#include <emscripten/heap.h>
#include <malloc.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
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

void raiseCaught(const char* what) noexcept {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    raiseOutOfMemory(what);
  } catch (const std::exception& e) {
    CallError::set(e.what(), std::strlen(e.what()));
  } catch (...) {
    raiseInternalError(what);
  }
}

void outputFrom(const char* what, void (*write)(void*), void* context) noexcept {
  Output::release();
  guarded(what, [&] {
    write(context);
    Output::publish();
  });
  if (CallError::block.pending) Output::release();
}

}  // namespace ikplay::wasm

using ikplay::wasm::CallError;
using ikplay::wasm::LiveObject;
using ikplay::wasm::Output;
extern "C" {
// The blocks' byte addresses (CallError::Block, Output::Block): JS reads the error flag from HEAP32 after every call,
// and the message from HEAPU8 when it is set, without a call of its own; a structured result's place from the other.
EMSCRIPTEN_KEEPALIVE unsigned ikplay_call_error_block() {
  return static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(&CallError::block));
}
EMSCRIPTEN_KEEPALIVE unsigned ikplay_output_block() {
  return static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(&Output::block));
}
// Called once JS has copied the result out.
EMSCRIPTEN_KEEPALIVE void ikplay_output_release() { Output::release(); }
// Bytes malloc has handed out and not had back: flat over repeated failed calls when nothing leaks.
EMSCRIPTEN_KEEPALIVE double ikplay_heap_bytes() { return static_cast<double>(mallinfo().uordblks); }
// Scenes and solvers alive, so tests can check that dispose() frees all.
EMSCRIPTEN_KEEPALIVE int ikplay_live_objects() { return LiveObject::count; }
}
