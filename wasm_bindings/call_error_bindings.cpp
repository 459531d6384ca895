// embind layer for the error channel (js_interop.hpp, CallError) and the heap figures leak tests read.
#include <emscripten/bind.h>
#include <emscripten/heap.h>
#include <malloc.h>

#include <cstdint>
#include <string>

#include "js_interop.hpp"

namespace ikplay::wasm {

std::string outOfMemoryMessage(const char* what) {
  const size_t mib = emscripten_get_heap_size() >> 20;
  return std::string("out of memory while ") + what + " (the module's heap is " + std::to_string(mib) +
         " MiB and could not grow; README, \"Reliability\", lists the limits of one request)";
}

namespace {

// The message of the failed call, and the flag lowered for the next.
std::string takeCallError() {
  CallError::pending = 0;
  std::string message;
  message.swap(CallError::message);
  return message;
}

}  // namespace

EMSCRIPTEN_BINDINGS(ikplay_call_error) {
  // The flag's byte address: JS reads it from HEAP32 after every call, without a call of its own.
  emscripten::function(
      "callErrorFlag", +[] { return static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(&CallError::pending)); });
  emscripten::function("takeCallError", &takeCallError);
  // Bytes malloc has handed out and not had back: flat over repeated failed calls when nothing leaks.
  emscripten::function(
      "heapBytes", +[] { return static_cast<double>(mallinfo().uordblks); });
}

}  // namespace ikplay::wasm
