#include "mintime/arm_parameters.hpp"

#include <string>

#include "mintime/error.hpp"

namespace mintime {

void validate(const ArmParameters& p, const char* prefix) {
  const std::string pre = prefix;
  require_positive(pre + "m1", p.m1);
  require_positive(pre + "m2", p.m2);
  require_positive(pre + "l1", p.l1);
  require_positive(pre + "l2", p.l2);
  require_non_negative(pre + "g", p.g);
}

}  // namespace mintime
