// timeseries.csv (docs/interface.md): the session's frames at output.rate_hz, written as they
// come, atomically; rewinds with the session's snapshots.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/csv.hpp"
#include "sim/frame.hpp"

namespace iwdsim::io {

/// Row k holds the state at the start of recorded frame k and the input applied during it
/// (shortest round-trip form, so a replay reproduces them bit for bit), plus a final row.
class TimeseriesRecorder final : public sim::FrameObserver {
 public:
  /// Records every `frames_per_row`-th frame of a run of `model` into `file`.
  TimeseriesRecorder(const std::filesystem::path& file, const core::VehicleModel& model,
                     const core::Driver& driver, long frames_per_row);
  void on_frame_start(const sim::FrameStart& f) override;
  void on_finish(const sim::FrameStart& last) override;
  std::any save() const override;
  void restore(const std::any& saved) override;
  /// Renames the file into place.
  void commit() { file_.commit(); }

 private:
  void write_row(const sim::FrameStart& f);
  mutable AtomicFile file_;  // save() reads its position
  long frames_per_row_;
  std::string line_;
  std::vector<double> channels_;
};

/// inputs.csv (docs/interface.md): the input of every frame (t_s, h, steer_wheel_rad, brake),
/// in shortest round-trip form, so that a replay (`driver: { type: replay, file: inputs.csv }`)
/// reproduces the run bit for bit whatever rate the timeseries was recorded at.
class InputsRecorder final : public sim::FrameObserver {
 public:
  explicit InputsRecorder(const std::filesystem::path& file);
  void on_frame_start(const sim::FrameStart& f) override;
  std::any save() const override;
  void restore(const std::any& saved) override;
  void commit() { file_.commit(); }

 private:
  mutable AtomicFile file_;  // save() reads its position
  std::string line_;
};

}  // namespace iwdsim::io
