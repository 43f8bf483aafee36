// Real-time pacing of a session (docs/model.md §5): physics frames held to the wall clock by
// sleeping, late frames counted, and after an overrun beyond a bound the schedule restarts from
// the wall clock instead of running a burst of frames faster than real time.
#pragma once

#include <algorithm>
#include <cstdint>

namespace iwdsim::sim {

/// The clock a real-time loop reads and sleeps on.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now_s() = 0;                ///< monotonic time [s]
  virtual void sleep_until(double t_s) = 0;  ///< returns at or after t_s (never busy-waits)
};

/// std::chrono::steady_clock; sleeps with std::this_thread::sleep_until.
class SteadyClock final : public Clock {
 public:
  double now_s() override;
  void sleep_until(double t_s) override;
};

/// A clock that only moves when slept on: every sleep ends exactly at its target, so a loop
/// runs one frame per iteration at full speed (tests), as if every frame were computed in no
/// time. `stall(s)` makes the next reading jump ahead, as a debugger stop would.
class FakeClock final : public Clock {
 public:
  double now_s() override { return t_; }
  void sleep_until(double t_s) override { t_ = std::max(t_, t_s); }
  void advance(double s) { t_ += s; }

 private:
  double t_ = 0.0;
};

struct PacerSettings {
  double frame_s = 0.01;    ///< physics frame length (simulated time) [s], > 0
  double time_scale = 1.0;  ///< simulated seconds per wall second, (0, 16]
  double max_lag_s = 0.25;  ///< wall-time lag beyond which the schedule restarts [s], > 0
  double render_hz = 60.0;  ///< drawing rate, independent of the physics [1/s], > 0
};

/// Counters of the pacing.
struct PacerStats {
  std::int64_t frames = 0;       ///< physics frames run
  std::int64_t late_frames = 0;  ///< frames that finished after the next frame was due
  std::int64_t resyncs = 0;      ///< restarts of the schedule after a lag beyond max_lag_s
  std::int64_t renders = 0;
  double max_lag_s = 0.0;  ///< largest lag seen at a frame start [s]
};

/// Decides, against a clock, when the next physics frame and the next drawing are due. The
/// loop asks `next()`; it answers whether to step a frame, draw, or sleep (it has then slept).
class RealtimePacer {
 public:
  enum class Action { kStep, kRender, kIdle };

  RealtimePacer(Clock& clock, PacerSettings settings);

  /// What to do now. kStep: run one physics frame, then call frame_done(). kRender: draw the
  /// latest state, then call render_done(). kIdle: nothing was due; the pacer slept until the
  /// next deadline (or returned at once when paused and `idle_s` is 0).
  Action next(double idle_s = 0.05);
  void frame_done();
  void render_done();

  void set_paused(bool paused);
  bool paused() const { return paused_; }
  /// New time scale; the schedule restarts from now.
  void set_time_scale(double scale);
  double time_scale() const { return s_.time_scale; }
  /// Restarts the schedule from now (after a rewind or a restart of the session).
  void resync();

  const PacerStats& stats() const { return stats_; }
  double frame_wall_s() const { return s_.frame_s / s_.time_scale; }  ///< wall time per frame

 private:
  double due_s(std::int64_t frame) const {
    return anchor_wall_ + static_cast<double>(frame - anchor_frame_) * frame_wall_s();
  }
  Clock& clock_;
  PacerSettings s_;
  PacerStats stats_;
  double anchor_wall_ = 0.0;
  std::int64_t anchor_frame_ = 0;
  double next_render_ = 0.0;
  bool paused_ = false;
};

}  // namespace iwdsim::sim
