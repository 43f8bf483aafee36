// Speed traces (docs/model.md §7.1).
#include "core/trace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/param_table.hpp"

namespace iwdsim::core {

std::vector<TraceRangeProblem> trace_range_problems(const TracePoint& p) {
  std::vector<TraceRangeProblem> out;
  if (p.t_s > kTraceMaxTime_s)
    out.push_back({TraceRangeProblem::Value::kTime, format_number(p.t_s) + " s",
                   "a time of at most " + format_number(kTraceMaxTime_s) +
                       " s (one day: the longest run iwdsim simulates)"});
  if (p.speed_mps > kTraceMaxSpeed_mps)
    out.push_back({TraceRangeProblem::Value::kSpeed, format_number(p.speed_mps) + " m/s",
                   "a speed in [0, " + format_number(kTraceMaxSpeed_mps) + "] m/s (" +
                       format_number(kTraceMaxSpeed_mps * 3.6) + " km/h)"});
  return out;
}

Trace::Trace(std::vector<TracePoint> points) : pts_(std::move(points)) {
  if (pts_.size() < 2) throw std::invalid_argument("Trace: at least two points");
  if (pts_.front().t_s != 0.0) throw std::invalid_argument("Trace: the first time must be 0");
  for (std::size_t i = 0; i < pts_.size(); ++i) {
    const TracePoint& p = pts_[i];
    if (!std::isfinite(p.t_s) || !std::isfinite(p.speed_mps) || !(p.speed_mps >= 0.0) ||
        !(std::fabs(p.grade) < 1.0) || !trace_range_problems(p).empty())
      throw std::invalid_argument("Trace: a point out of range");
    if (i > 0 && !(p.t_s > pts_[i - 1].t_s))
      throw std::invalid_argument("Trace: times must increase strictly");
  }
  dist_.assign(pts_.size(), 0.0);
  for (std::size_t i = 1; i < pts_.size(); ++i)
    dist_[i] = dist_[i - 1] +
               0.5 * (pts_[i - 1].speed_mps + pts_[i].speed_mps) * (pts_[i].t_s - pts_[i - 1].t_s);
}

std::size_t Trace::segment(double t) const {
  if (t <= pts_.front().t_s) return 0;
  if (t >= pts_.back().t_s) return pts_.size() - 2;
  const auto it = std::upper_bound(pts_.begin(), pts_.end(), t,
                                   [](double x, const TracePoint& p) { return x < p.t_s; });
  return static_cast<std::size_t>(it - pts_.begin()) - 1;
}

double Trace::speed_at(double t) const {
  if (t <= pts_.front().t_s) return pts_.front().speed_mps;
  if (t >= pts_.back().t_s) return pts_.back().speed_mps;
  const std::size_t i = segment(t);
  const TracePoint &a = pts_[i], &b = pts_[i + 1];
  return a.speed_mps + (t - a.t_s) / (b.t_s - a.t_s) * (b.speed_mps - a.speed_mps);
}

double Trace::accel_at(double t) const {
  if (t < pts_.front().t_s || t >= pts_.back().t_s) return 0.0;
  const std::size_t i = segment(t);
  const TracePoint &a = pts_[i], &b = pts_[i + 1];
  return (b.speed_mps - a.speed_mps) / (b.t_s - a.t_s);
}

double Trace::distance_at(double t) const {
  if (t <= pts_.front().t_s) return 0.0;
  if (t >= pts_.back().t_s) return dist_.back();
  const std::size_t i = segment(t);
  const double dt = t - pts_[i].t_s;
  return dist_[i] + dt * 0.5 * (pts_[i].speed_mps + speed_at(t));
}

std::pair<double, double> Trace::speed_range(double t0, double t1) const {
  t0 = std::clamp(t0, pts_.front().t_s, pts_.back().t_s);
  t1 = std::clamp(t1, t0, pts_.back().t_s);
  double lo = std::min(speed_at(t0), speed_at(t1)), hi = std::max(speed_at(t0), speed_at(t1));
  // a piecewise-linear function has its extremes at the ends or at samples inside
  for (std::size_t i = segment(t0) + 1; i < pts_.size() && pts_[i].t_s < t1; ++i) {
    lo = std::min(lo, pts_[i].speed_mps);
    hi = std::max(hi, pts_[i].speed_mps);
  }
  return {lo, hi};
}

bool Trace::has_grade() const {
  return std::any_of(pts_.begin(), pts_.end(), [](const TracePoint& p) { return p.grade != 0.0; });
}

std::pair<double, double> speed_band_mps(const Trace& trace, double t) {
  const auto [lo, hi] = trace.speed_range(t - kBandTime_s, t + kBandTime_s);
  return {lo - kBandSpeed_mps, hi + kBandSpeed_mps};
}

TraceGradeRoute::TraceGradeRoute(const Trace& trace, RoadPoint base) : base_(base) {
  base_.curvature_per_m = 0.0;
  const auto& d = trace.distance_m();
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!s_.empty() && !(d[i] > s_.back())) continue;  // standing: the first sample's grade
    s_.push_back(d[i]);
    grade_.push_back(trace.points()[i].grade);
  }
}

RoadPoint TraceGradeRoute::at(double s) const {
  RoadPoint p = base_;
  if (s <= s_.front()) {
    p.grade = grade_.front();
  } else if (s >= s_.back()) {
    p.grade = grade_.back();
  } else {
    const auto it = std::upper_bound(s_.begin(), s_.end(), s);
    const std::size_t i = static_cast<std::size_t>(it - s_.begin()) - 1;
    const double w = (s - s_[i]) / (s_[i + 1] - s_[i]);
    p.grade = grade_[i] + w * (grade_[i + 1] - grade_[i]);
  }
  return p;
}

double TraceGradeRoute::length_m() const {
  return std::numeric_limits<double>::infinity();
}

}  // namespace iwdsim::core
