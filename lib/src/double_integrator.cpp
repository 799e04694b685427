#include "mintime/double_integrator.hpp"

#include <cmath>
#include <string>

#include "mintime/error.hpp"

namespace mintime {

void validate(const ControlBounds& b, const char* prefix) {
  const std::string pre = prefix;
  if (!std::isfinite(b.lower) || b.lower >= 0.0)
    throw InvalidInput(pre + "lower", format_value(b.lower), "must be finite and negative");
  require_positive(pre + "upper", b.upper);
}

}  // namespace mintime
