// A flag per joint or link (held at a limit, periodic, taken, ...): one byte each rather than std::vector<bool>'s bits,
// whose packing is a shift and a mask per read in the solvers' loops and its own code in the module (its
// instantiations were about 3 kB of the WebAssembly code).
#pragma once

#include <vector>

namespace ikplay {

using Flags = std::vector<char>;

}  // namespace ikplay
