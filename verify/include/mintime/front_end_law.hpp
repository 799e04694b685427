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
  /// Its calls work in a fork of this process (the front end keeps its state consistent across
  /// fork: process_pool's ForkHooks), so sweeps and coverage may run it in worker processes;
  /// otherwise it runs in this process only, and a sweep of it is refused.
  bool survives_fork = false;
};

}  // namespace mintime
