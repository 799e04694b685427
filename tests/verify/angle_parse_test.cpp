#include "angle_parse.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "mintime/error.hpp"

namespace mintime {
namespace {

constexpr double pi = std::numbers::pi;

TEST(AngleParse, NumbersAndMultiplesOfPi) {
  EXPECT_EQ(parse_angle("a", "1.5"), 1.5);
  EXPECT_EQ(parse_angle("a", "+2"), 2.0);
  EXPECT_EQ(parse_angle("a", "-0.25"), -0.25);
  EXPECT_EQ(parse_angle("a", "pi"), pi);
  EXPECT_EQ(parse_angle("a", "-pi/3"), -pi / 3);
  EXPECT_EQ(parse_angle("a", "PI/2"), pi / 2);
  EXPECT_EQ(parse_angle("a", "2*pi/3"), 2 * pi / 3);
  EXPECT_EQ(parse_angle("a", "-0.5pi"), -0.5 * pi);
  EXPECT_EQ(parse_angle("a", " - pi / 2 "), -pi / 2);
}

TEST(AngleParse, RejectsWhatIsNotAnAngleNamingTheField) {
  for (const char* bad : {"", "abc", "pi/0", "pi/", "2**pi", "pi*2", "1.5rad", "nan", "inf", "-inf",
                          "1e999"}) {
    try {
      parse_angle("--theta1-start", bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InvalidInput& e) {
      EXPECT_EQ(e.field(), "--theta1-start");
    }
  }
}

}  // namespace
}  // namespace mintime
