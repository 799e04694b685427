// The command line's exit status by failure class, from the exception a command lets through:
// bad input 2, output 4, a numerical failure 3, and a bug -- a std::logic_error or anything that
// is none of mintime's classes -- 70 (EX_SOFTWARE), never 3 (which would read as "unverified").

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "commands.hpp"
#include "mintime/control_law.hpp"
#include "mintime/error.hpp"

namespace mintime::cli {
namespace {

// The exit status report_exception gives `error`, and the line it writes.
template <class Error>
std::pair<int, std::string> reported(const Error& error) {
  std::ostringstream err;
  const int status = report_exception(std::make_exception_ptr(error), err);
  return {status, err.str()};
}

TEST(ReportException, EachClassHasItsExitStatus) {
  EXPECT_EQ(reported(InvalidInput("--v-max", "-1", "must be positive")).first, 2);
  EXPECT_EQ(reported(OutputError("cannot write 'x'")).first, 4);
  EXPECT_EQ(reported(std::filesystem::filesystem_error("mkdir", std::make_error_code(std::errc::permission_denied)))
                .first,
            4);
  EXPECT_EQ(reported(NumericalFailure("the recursion did not converge")).first, 3);
  EXPECT_EQ(reported(LawFailure("the law returned nan")).first, 3);  // a LawFailure is a NumericalFailure
}

TEST(ReportException, ABugIsAnInternalErrorNotAFailedComputation) {
  for (const auto& [status, text] : {reported(std::logic_error("no successful factorization")),
                                     reported(std::invalid_argument("order n < 0")),
                                     reported(std::runtime_error("something unexpected")),
                                     reported(std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again), "fork"))}) {
    EXPECT_EQ(status, 70) << text;
    EXPECT_NE(text.find("mintime: internal error: "), std::string::npos) << text;
    EXPECT_NE(text.find("a bug in mintime"), std::string::npos) << text;
  }
  EXPECT_EQ(reported(42).first, 70);  // not even a std::exception
}

TEST(ReportException, TheMessageIsTheErrorsOwnOnOneLine) {
  const auto [status, text] = reported(InvalidInput("--v-max", "-1", "must be positive"));
  EXPECT_EQ(text, "mintime: error: --v-max = -1: must be positive\n");
  EXPECT_EQ(reported(NumericalFailure("it did not converge")).second, "mintime: failed: it did not converge\n");
}

}  // namespace
}  // namespace mintime::cli
