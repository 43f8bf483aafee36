// Batch runs (docs/interface.md): a scenario's session stepped to its end, its outputs written
// into a folder (summary.json, timeseries.csv, route.csv, requirements.csv), each atomically.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "io/scenario.hpp"
#include "sim/run_result.hpp"
#include "sim/session.hpp"

namespace iwdsim::io {

/// Progress report during a run (called about twice a second once a run has lasted 1 s).
struct Progress {
  double t_s = 0, distance_m = 0, fraction = 0;  ///< fraction of the stop condition reached
};

struct BatchOptions {
  std::function<void(const Progress&)> progress;
  /// Shared maps (e.g. a campaign's); when null, the run measures a map of its own.
  sim::HandlingMaps* handling_maps = nullptr;
  /// More observers of the session (a campaign's figures); each must outlive the run.
  std::vector<sim::FrameObserver*> observers;
  /// Called with the temporary folder once the run's files are in it, before the folder is
  /// swapped in (the command line writes report.html there).
  std::function<void(const std::filesystem::path&)> before_commit;
  /// Makes the session's driver instead of the scenario's (a script's own); empty: the
  /// scenario's.
  sim::Session::DriverFactory make_driver;
  /// Called after every frame's checkpoint (a host's own check for signals: the Python module).
  std::function<void()> after_frame;
};

/// Result of a run: the typed result and the summary as written.
struct BatchResult {
  sim::RunResult result;
  nlohmann::json summary;
  std::filesystem::path out_dir;
};

/// The files of a finished session: route.csv (the route as driven, every metre),
/// requirements.csv and summary.json, each atomically, into `out_dir` (a ResultDir's temporary
/// folder). Returns the summary.
nlohmann::json write_run_outputs(const sim::Session& session, const sim::RunResult& result,
                                 const std::filesystem::path& out_dir);

class TimeseriesRecorder;
class ResultDir;

/// The result folder of a session, for a caller that steps the session itself (the Python
/// module's Session; run_batch): refused before anything runs, the session's timeseries recorded
/// into it, its files written and the folder swapped in at the end, as run_batch does.
class RunFolder {
 public:
  /// Refuses out_dir (io::InputError) when it may not be replaced or is in use.
  explicit RunFolder(const std::filesystem::path& out_dir);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;
  /// Records `session`'s timeseries.csv at its scenario's output rate (none at rate 0) from its
  /// next frame on; the folder must outlive the session.
  void record(sim::Session& session);
  /// The files of the finished session (write_run_outputs), then `before_commit`, then the
  /// folder swapped in with its manifest. Returns the summary.
  nlohmann::json commit(const sim::Session& session, const sim::RunResult& r,
                        const std::function<void(const std::filesystem::path&)>& before_commit);
  const std::filesystem::path& out_dir() const { return out_dir_; }

 private:
  std::filesystem::path out_dir_;
  std::unique_ptr<ResultDir> dir_;
  std::unique_ptr<TimeseriesRecorder> recorder_;
};

/// Runs the scenario into the result folder out_dir (io::ResultDir: built aside, swapped in
/// whole with its manifest.json). Throws InputError when out_dir may not be replaced or is in
/// use, core::NumericalError or Interrupted (out_dir is then as it was, and nothing is left
/// beside it), std::runtime_error on I/O failure.
BatchResult run_batch(const Scenario& s, const std::filesystem::path& out_dir,
                      const BatchOptions& opt = {});

}  // namespace iwdsim::io
