#include "mintime/front_end_problem.hpp"

#include <set>

#include "mintime/error.hpp"

namespace mintime {
namespace {

// `given`, or prefix1 … prefixN without; InvalidInput naming `field` for a bad list.
std::vector<std::string> names_of(const std::vector<std::string>& given, int count, const std::string& prefix,
                                  const std::string& field) {
  if (given.empty()) {
    std::vector<std::string> names;
    for (int i = 1; i <= count; ++i) names.push_back(prefix + std::to_string(i));
    return names;
  }
  if (given.size() != static_cast<std::size_t>(count))
    throw InvalidInput(field, std::to_string(given.size()) + " names", "must name all " + std::to_string(count));
  std::set<std::string> seen;
  for (const std::string& name : given) {
    if (name.empty()) throw InvalidInput(field, "''", "must not hold an empty name");
    if (!seen.insert(name).second) throw InvalidInput(field, "'" + name + "'", "names two of them");
  }
  return given;
}

}  // namespace

FrontEndProblem named(const FrontEndProblem& p) {
  FrontEndProblem r = p;
  r.state_names = names_of(p.state_names, p.problem.state_count(), "x", "state_names");
  r.control_names = names_of(p.control_names, p.problem.control_count(), "u", "control_names");
  r.path_names = names_of(p.path_names, p.problem.path_count(), "c", "path_names");
  return r;
}

}  // namespace mintime
