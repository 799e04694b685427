#include "check_text.hpp"

#include <cstdio>

#include "mintime/error.hpp"

namespace mintime::detail {

std::string text(const char* format, double a, double b, double c) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, a, b, c);
  return buffer;
}

std::string format_state(const Eigen::VectorXd& x) {
  std::string out = "(";
  for (Eigen::Index i = 0; i < x.size(); ++i) out += (i ? ", " : "") + format_value(x(i));
  return out + ")";
}

}  // namespace mintime::detail
