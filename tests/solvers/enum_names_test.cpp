// The name tables of lib's and solvers' enums (mintime/enum_names.hpp): every table names each
// value once, its names parse back to their values, and nothing else parses.

#include "mintime/enum_names.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "mintime/arc_structure.hpp"
#include "mintime/arm_problems.hpp"
#include "mintime/arm_simulation.hpp"
#include "mintime/coriolis_model.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/joint_observer.hpp"
#include "mintime/measurement_noise.hpp"
#include "mintime/switching_time_refinement.hpp"
#include "mintime/transcription.hpp"

namespace mintime {
namespace {

template <NamedEnum E>
void expect_one_to_one(std::size_t enumerators) {
  std::set<int> values;
  std::set<std::string> names;
  for (const EnumName<E>& entry : enum_names(E{})) {
    EXPECT_TRUE(values.insert(static_cast<int>(entry.value)).second) << entry.name << ": value named twice";
    EXPECT_TRUE(names.insert(std::string(entry.name)).second) << entry.name << ": name used twice";
    EXPECT_EQ(parse_enum<E>(entry.name), entry.value) << entry.name;
    EXPECT_EQ(enum_name(entry.value), entry.name);
  }
  EXPECT_EQ(values.size(), enumerators) << "a value without a name";
  EXPECT_EQ(enum_name_list<E>().size(), enumerators);
  EXPECT_FALSE(parse_enum<E>("").has_value());
  EXPECT_FALSE(parse_enum<E>("unknown").has_value());
  EXPECT_EQ(enum_name(static_cast<E>(99)), "unknown");
}

TEST(EnumNames, EveryTableNamesEachValueOnceAndParsesItBack) {
  expect_one_to_one<CoriolisModel>(2);
  expect_one_to_one<TorqueEvaluation>(2);
  expect_one_to_one<NoiseDistribution>(3);
  expect_one_to_one<ObserverKind>(2);
  expect_one_to_one<JointLawKind>(3);
  expect_one_to_one<CollocationMethod>(2);
  expect_one_to_one<ArmJoints>(3);
  expect_one_to_one<MumpsOrdering>(7);
  expect_one_to_one<LinearSolver>(2);
  expect_one_to_one<MuStrategy>(2);
  expect_one_to_one<MuOracle>(4);
  expect_one_to_one<StartStrategy>(3);
  expect_one_to_one<SolveStatus>(5);
  expect_one_to_one<RefinementStatus>(3);
  expect_one_to_one<ArcKind>(3);
  expect_one_to_one<AttemptKind>(5);
}

TEST(EnumNames, NamesAreTheCommandLinesSpelling) {
  // Reports print these names and scripts pass them back: they are part of the interface.
  EXPECT_EQ(to_string(CoriolisModel::PaperPrinted), "paper");
  EXPECT_EQ(to_string(CollocationMethod::HermiteSimpson), "hermite-simpson");
  EXPECT_EQ(to_string(JointLawKind::Ptos), "ptos");
  EXPECT_EQ(enum_name(StartStrategy::DirectThenFeasibleFirst), "direct-then-feasible");
  EXPECT_EQ(enum_name(MuOracle::QualityFunction), "quality-function");  // Ipopt's own spelling
  EXPECT_EQ(parse_enum<ArmJoints>("2"), ArmJoints::Joint2);
  EXPECT_EQ(enum_name_list<LinearSolver>().front(), "multifrontal");  // the default comes first
}

}  // namespace
}  // namespace mintime
