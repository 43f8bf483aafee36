// Real-time pacing (docs/model.md §5).
#include "sim/realtime.hpp"

#include <chrono>
#include <stdexcept>
#include <thread>

namespace iwdsim::sim {

double SteadyClock::now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void SteadyClock::sleep_until(double t_s) {
  const auto target = std::chrono::steady_clock::time_point(
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(t_s)));
  std::this_thread::sleep_until(target);
}

RealtimePacer::RealtimePacer(Clock& clock, PacerSettings settings) : clock_(clock), s_(settings) {
  if (!(s_.frame_s > 0) || !(s_.time_scale > 0) || !(s_.max_lag_s > 0) || !(s_.render_hz > 0))
    throw std::invalid_argument("RealtimePacer: frame, time scale, lag bound and render rate > 0");
  resync();
}

void RealtimePacer::resync() {
  anchor_wall_ = clock_.now_s();
  anchor_frame_ = stats_.frames;
  next_render_ = anchor_wall_;
}

void RealtimePacer::set_paused(bool paused) {
  if (paused_ && !paused) resync();  // no burst for the time spent paused
  paused_ = paused;
}

void RealtimePacer::set_time_scale(double scale) {
  if (!(scale > 0)) throw std::invalid_argument("RealtimePacer: time scale must be > 0");
  s_.time_scale = scale;
  resync();
}

RealtimePacer::Action RealtimePacer::next(double idle_s) {
  const double now = clock_.now_s();
  // Drawing a whole interval overdue goes first: physics slower than real time (a slow build,
  // a high time scale) must not freeze the picture.
  if (now >= next_render_ + 1.0 / s_.render_hz) return Action::kRender;
  if (!paused_) {
    const double due = due_s(stats_.frames);
    if (now >= due) {
      const double lag = now - due;
      stats_.max_lag_s = std::max(stats_.max_lag_s, lag);
      if (lag > s_.max_lag_s) {  // a stall: start the schedule again from now, no burst
        ++stats_.resyncs;
        anchor_wall_ = now;
        anchor_frame_ = stats_.frames;
      }
      return Action::kStep;
    }
  }
  if (now >= next_render_) return Action::kRender;
  double wake = next_render_;
  if (!paused_)
    wake = std::min(wake, due_s(stats_.frames));
  else if (idle_s > 0)
    wake = std::min(wake, now + idle_s);
  clock_.sleep_until(wake);
  return Action::kIdle;
}

void RealtimePacer::frame_done() {
  ++stats_.frames;
  // Late: this frame ended after the next one was due (beyond the lag bound it resyncs).
  if (clock_.now_s() > due_s(stats_.frames)) ++stats_.late_frames;
}

void RealtimePacer::render_done() {
  ++stats_.renders;
  const double now = clock_.now_s();
  next_render_ += 1.0 / s_.render_hz;
  if (next_render_ < now) next_render_ = now + 1.0 / s_.render_hz;  // drawing fell behind
}

}  // namespace iwdsim::sim
