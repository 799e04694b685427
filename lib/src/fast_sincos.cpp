#include "mintime/fast_sincos.hpp"

namespace mintime {

SinCos library_sincos(double x) { return {std::sin(x), std::cos(x)}; }

}  // namespace mintime
