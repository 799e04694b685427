#include "mintime/soundness.hpp"

#include <algorithm>
#include <sstream>

#include "mintime/printf_string.hpp"

namespace mintime {

std::vector<std::string> SoundnessRow::failed_checks() const {
  std::vector<std::string> names;
  for (const Check& c : report.checks)
    if (c.status == CheckStatus::Fail) names.push_back(c.name);
  return names;
}

std::vector<SoundnessRow> soundness_rows(const Problem& problem, const LawUnderTest& correct,
                                         const std::vector<LawUnderTest>& wrong, const ProblemVerificationOptions& o) {
  std::vector<SoundnessRow> rows{{true, verify_problem(problem, correct, o)}};
  for (const LawUnderTest& law : wrong) rows.push_back({false, verify_problem(problem, law, o)});
  return rows;
}

bool sound(const std::vector<SoundnessRow>& rows) {
  return std::all_of(rows.begin(), rows.end(), [](const SoundnessRow& r) { return r.as_expected(); });
}

std::string format_soundness(const std::vector<SoundnessRow>& rows) {
  std::ostringstream out;
  for (const SoundnessRow& r : rows) {
    std::string failed;
    for (const std::string& name : r.failed_checks()) {
      if (!failed.empty()) failed += ", ";
      failed += name;
    }
    out << printf_string("  %-40s %-10s %-13s %s\n", r.report.law_name.c_str(), to_string(r.report.verdict).c_str(),
                         r.as_expected() ? "as expected" : "NOT EXPECTED", failed.empty() ? "-" : failed.c_str());
  }
  out << (sound(rows) ? "sound: the correct law passes and every wrong one fails\n"
                      : "NOT sound: a row is not as expected\n");
  return out.str();
}

}  // namespace mintime
