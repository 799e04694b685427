#pragma once
// A law a front end hands over in place of the option `law` (a Python callable), for the requests
// that run a law: verify and reproduce.

#include <functional>
#include <string>

#include "mintime/control_law.hpp"

namespace mintime {

/// Its name, and the law made for the problem's n states and m controls, which the request knows.
struct FrontEndLaw {
  std::string name;
  std::function<LawUnderTest(int n, int m)> make;
};

}  // namespace mintime
