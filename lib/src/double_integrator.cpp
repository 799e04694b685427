#include "mintime/double_integrator.hpp"

#include <cmath>
#include <string>

#include "mintime/error.hpp"

namespace mintime {

void validate(const ControlBounds& b, const char* prefix) {
  const std::string pre = prefix;
  require_negative(pre + "lower", b.lower);
  require_positive(pre + "upper", b.upper);
}

}  // namespace mintime
