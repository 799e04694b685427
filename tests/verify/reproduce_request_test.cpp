// `mintime reproduce` as a typed request: the options that need noise, the controller's model
// and the arrival band's defaults under noise, decided once in the library for both front ends.

#include "mintime/reproduce_request.hpp"

#include <gtest/gtest.h>

#include <string>

#include "mintime/error.hpp"

namespace mintime {
namespace {

TEST(ReproduceRequest, ANoiseOptionWithoutNoiseIsRefusedNamingBoth) {
  for (const char* name : {"seed", "runs", "observer", "noise_bound"}) {
    ReproduceRequest r;
    const OptionValue value = std::string(name) == "observer" ? OptionValue(std::string("luenberger")) : OptionValue(3LL);
    set_reproduce_option(r, name, value);
    try {
      reproduction_request(r);
      ADD_FAILURE() << name;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(std::string(rendered(e, true).what()), option_flag(name) + " = given: needs --noise");
    }
  }
}

TEST(ReproduceRequest, TheControllersModelIsThePlantsUnlessGiven) {
  ReproduceRequest r;
  set_reproduce_option(r, "m2", OptionValue(2.0));
  ReproductionRequest run = reproduction_request(r);
  EXPECT_EQ(run.simulation.controller_model.m2, 2.0);  // the plant's, not the field's default 1
  set_reproduce_option(r, "controller_m2", OptionValue(1.5));
  run = reproduction_request(r);
  EXPECT_EQ(run.simulation.plant.m2, 2.0);
  EXPECT_EQ(run.simulation.controller_model.m2, 1.5);
}

// Under noise the true state fluctuates by mrad after arrival, so the band widens to 0.01 rad and
// 0.05 rad/s unless given; without noise it is the simulation's own.
TEST(ReproduceRequest, TheArrivalBandWidensUnderNoiseUnlessGiven) {
  ReproduceRequest quiet;
  EXPECT_EQ(reproduction_request(quiet).simulation.tolerance.position, ArmSimulationOptions{}.tolerance.position);
  ReproduceRequest noisy;
  set_reproduce_option(noisy, "noise", OptionValue(true));
  set_reproduce_option(noisy, "seed", OptionValue(std::string("18446744073709551615")));  // 2^64 - 1
  const ReproductionRequest run = reproduction_request(noisy);
  EXPECT_EQ(run.simulation.tolerance.position, 0.01);
  EXPECT_EQ(run.simulation.tolerance.velocity, 0.05);
  EXPECT_EQ(run.simulation.estimation.noise.seed, 18446744073709551615ULL);
  set_reproduce_option(noisy, "position_tolerance", OptionValue(0.02));
  EXPECT_EQ(reproduction_request(noisy).simulation.tolerance.position, 0.02);
}

TEST(ReproduceRequest, AMonteCarloStudyRunsThePtosRemedyBesideTheLaw) {
  ReproduceRequest r;
  set_reproduce_option(r, "noise", OptionValue(true));
  set_reproduce_option(r, "runs", OptionValue(4LL));
  const MonteCarloRequest mc = monte_carlo_request(r);
  EXPECT_EQ(mc.runs, 4u);
  EXPECT_EQ(mc.laws, (std::vector<JointLawKind>{JointLawKind::SwitchingCurve, JointLawKind::Ptos}));
  set_reproduce_option(r, "runs", OptionValue(0LL));
  EXPECT_THROW(monte_carlo_request(r), InvalidInput);
}

}  // namespace
}  // namespace mintime
