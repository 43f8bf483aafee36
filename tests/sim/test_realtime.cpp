// Real-time pacing (docs/model.md §5) on a fake clock: one frame per frame time, late frames
// counted, no burst after a stall beyond the bound, pause and time scales.
#include <gtest/gtest.h>

#include "sim/realtime.hpp"

using namespace iwdsim;

namespace {

// Runs the pacer until the fake wall clock reaches `until_s`; `during_frame(k)` is called while
// frame k is "computed" (it may advance the clock, as a slow frame would).
template <class F>
void run_until(sim::RealtimePacer& p, sim::FakeClock& c, double until_s, F during_frame) {
  while (c.now_s() < until_s) {
    switch (p.next()) {
      case sim::RealtimePacer::Action::kStep:
        during_frame(p.stats().frames);
        p.frame_done();
        break;
      case sim::RealtimePacer::Action::kRender:
        p.render_done();
        break;
      case sim::RealtimePacer::Action::kIdle:
        break;
    }
  }
}

}  // namespace

TEST(Realtime, OneFramePerFrameTimeAndDrawingAtItsOwnRate) {
  sim::FakeClock clock;
  sim::RealtimePacer pacer(clock, {});
  run_until(pacer, clock, 10.0, [](std::int64_t) {});
  // 10 s of wall time at 10 ms frames: frames 0..1000 (the one due at 10 s included).
  EXPECT_NEAR(static_cast<double>(pacer.stats().frames), 1000.0, 1.0);
  EXPECT_NEAR(static_cast<double>(pacer.stats().renders), 600.0, 1.0);
  EXPECT_EQ(pacer.stats().late_frames, 0);
  EXPECT_EQ(pacer.stats().resyncs, 0);
}

TEST(Realtime, SlowFrameIsCountedLateAndNoBurstFollows) {
  sim::FakeClock clock;
  sim::RealtimePacer pacer(clock, {});
  // Frame 200 (due at 2 s) takes 0.5 s of wall time (a stall beyond the 0.25 s bound).
  run_until(pacer, clock, 3.0, [&](std::int64_t k) {
    if (k == 200) clock.advance(0.5);
  });
  EXPECT_EQ(pacer.stats().late_frames, 1);
  EXPECT_EQ(pacer.stats().resyncs, 1);
  const std::int64_t at3 = pacer.stats().frames;
  run_until(pacer, clock, 4.0, [](std::int64_t) {});
  // The second after the stall runs 100 frames, not 100 plus the 50 that were missed.
  EXPECT_NEAR(static_cast<double>(pacer.stats().frames - at3), 100.0, 1.0);
  // Frames 0..200 up to the stall, then 0.5 s of frames from 2.5 s to 3 s.
  EXPECT_NEAR(static_cast<double>(at3), 201.0 + 50.0, 1.0);
}

TEST(Realtime, ShortLagWithinTheBoundIsCaughtUp) {
  sim::FakeClock clock;
  sim::RealtimePacer pacer(clock, {});
  run_until(pacer, clock, 2.0, [&](std::int64_t k) {
    if (k == 100) clock.advance(0.1);  // 10 frames' worth, within the bound
  });
  EXPECT_EQ(pacer.stats().resyncs, 0);
  EXPECT_GE(pacer.stats().late_frames, 1);
  EXPECT_NEAR(static_cast<double>(pacer.stats().frames), 200.0, 1.0);  // nothing lost
}

TEST(Realtime, TimeScaleAndPause) {
  sim::FakeClock clock;
  sim::RealtimePacer pacer(clock, {});
  pacer.set_time_scale(4.0);
  run_until(pacer, clock, 1.0, [](std::int64_t) {});
  EXPECT_NEAR(static_cast<double>(pacer.stats().frames), 400.0, 1.0);
  pacer.set_paused(true);
  const std::int64_t before = pacer.stats().frames;
  run_until(pacer, clock, 3.0, [](std::int64_t) {});
  EXPECT_EQ(pacer.stats().frames, before);  // paused: no physics, still drawing
  pacer.set_time_scale(0.25);
  pacer.set_paused(false);
  run_until(pacer, clock, 4.0, [](std::int64_t) {});
  EXPECT_NEAR(static_cast<double>(pacer.stats().frames - before), 25.0, 1.0);  // no burst
  EXPECT_EQ(pacer.stats().late_frames, 0);
}
