// How the module reads a JSON number's text: with the JavaScript engine's own parser (correctly rounded, as the
// ECMAScript number grammar requires of V8 and every engine the package runs in) instead of musl's strtod, which
// computes in software 128-bit floating point in WebAssembly (long double is binary128 there): its code and the
// float128 routines it pulls in were 6.5 kB of the module's gzip (185.7 -> 179.2 kB, measured at 501beda), and
// 20,000 links' 160,000 numbers load a little faster through the engine (1.97 -> 1.63 s, Node, load 9).
//
// The link wraps strtod (-Wl,--wrap=strtod in CMakeLists.txt), so every call of it in the module comes here; the only
// caller is nlohmann's lexer, which hands over a token it has already checked against JSON's number grammar. Text
// outside that grammar (hex, inf, nan) is not a number here: the result is 0 with nothing read, as strtod's is for
// text it cannot read. The native build keeps the C library's strtod.
#include <emscripten.h>

// An import the glue defines: the engine parses the token (ASCII by the grammar above).
// clang-format off
EM_JS(double, ikplay_number_from_text, (const char* text, int length), {
  let s = "";
  for (let i = 0; i < length; i++) s += String.fromCharCode(HEAPU8[text + i]);
  return Number(s);
});
// clang-format on

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

const char* skipDigits(const char* p) {
  while (isDigit(*p)) ++p;
  return p;
}

}  // namespace

extern "C" double __wrap_strtod(const char* text, char** end) {
  const char* p = text;
  while (*p == ' ' || (*p >= '\t' && *p <= '\r')) ++p;
  const char* start = p;
  if (*p == '+' || *p == '-') ++p;
  const char* integer = p;
  p = skipDigits(p);
  bool digits = p != integer;
  if (*p == '.') {
    const char* fraction = p + 1;
    p = skipDigits(fraction);
    digits = digits || p != fraction;
  }
  if (!digits) {
    if (end) *end = const_cast<char*>(text);
    return 0.0;
  }
  if (*p == 'e' || *p == 'E') {
    const char* exponent = p + 1;
    if (*exponent == '+' || *exponent == '-') ++exponent;
    if (isDigit(*exponent)) p = skipDigits(exponent);
  }
  if (end) *end = const_cast<char*>(p);
  return ikplay_number_from_text(start, static_cast<int>(p - start));
}
