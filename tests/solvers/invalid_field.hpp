#pragma once
// The field an InvalidInput names, for the validation tests.

#include <string>

#include "mintime/error.hpp"

namespace mintime::testing {

/// The field of the InvalidInput that `action` throws; empty when it throws none.
template <class Action>
std::string invalid_field(Action&& action) {
  try {
    action();
  } catch (const InvalidInput& e) {
    return e.field();
  }
  return "";
}

}  // namespace mintime::testing
