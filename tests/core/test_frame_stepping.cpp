// Frame stepping (docs/model.md §5.1): the replayed error test of a frame's first step agrees
// with the integrator's own.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim_fixture.hpp"

using namespace iwdsim;

namespace {

// The paper 8x8 at 8 m/s on a dry road, the pedal alternating every frame between two values as
// the automatic driver's does: the case in which first steps are rejected.
core::DriverInput pedal(long k) {
  return {k % 2 ? 0.35 : 0.3, 0.0, 0.0};
}

}  // namespace

TEST(FrameStepping, ReplayedErrorTestPredictsTheRejectedFirstSteps) {
  test::Run run(core::paper_8x8(), {0, 0, 0.8, 0.02}, 8.0);
  core::Simulator& sim = *run.sim;
  long probe_fails = 0, rejected_frames = 0, both = 0, frames = 0;
  for (long k = 0; k < 500; ++k) {
    sim.set_input(pedal(k));
    const core::StepProbe p = sim.probe_first_step();
    const long before = sim.stats().rejected_steps;
    sim.step_frame(pedal(k));
    const bool rejected = sim.stats().rejected_steps > before;
    const bool fails = p.error_norm > 1.0;
    probe_fails += fails;
    rejected_frames += rejected;
    both += fails && rejected;
    ++frames;
    ASSERT_EQ(p.weighted_error.size(), sim.state().size());
  }
  std::printf("%ld frames: first try fails (replayed) %ld, frames with a rejection %ld, both %ld\n",
              frames, probe_fails, rejected_frames, both);
  // Measured: 481 predicted, 480 frames with a rejection, 480 both. A first try at the edge of
  // the test (norm ≈ 1) may go either way with the integrator's own rounding.
  EXPECT_GT(probe_fails, 100);           // the case does reject
  EXPECT_GE(both, probe_fails - 5);      // the predicted failures happened
  EXPECT_GE(both, rejected_frames - 5);  // and the rejections were predicted
}
