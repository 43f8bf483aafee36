// Batch runs (docs/interface.md): load, make a session, step it to its end, write.
#include "io/batch.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "io/analysis_output.hpp"
#include "io/csv.hpp"
#include "io/interrupt.hpp"
#include "io/result_dir.hpp"
#include "io/route_export.hpp"
#include "io/summary.hpp"
#include "io/timeseries_recorder.hpp"
#include "road/route_geometry.hpp"

namespace iwdsim::io {

namespace fs = std::filesystem;

nlohmann::json write_run_outputs(const sim::Session& session, const sim::RunResult& r,
                                 const fs::path& out_dir) {
  const nlohmann::json j = summary_json(r);
  // The route as driven: geometry and road functions every metre, for the report and others.
  const core::Route& route = session.route();
  road::RouteGeometry geometry(route);
  const double length = std::min(route.length_m(), std::max(r.distance_m, 1.0) + 20.0);
  write_route_csv(out_dir / "route.csv", route, geometry, length, 1.0);
  checkpoint("between-files");
  write_requirements_csv(out_dir / "requirements.csv", r.duty, r.duty_config);
  write_file_atomic(out_dir / "summary.json", j.dump(2) + "\n");
  return j;
}

RunFolder::RunFolder(const fs::path& out_dir)
    : out_dir_(out_dir), dir_(std::make_unique<ResultDir>(out_dir)) {}

RunFolder::~RunFolder() = default;

void RunFolder::record(sim::Session& session) {
  const Scenario& s = session.scenario();
  if (s.output.rate_hz <= 0) return;
  recorder_ = std::make_unique<TimeseriesRecorder>(
      dir_->path() / "timeseries.csv", session.model(), session.driver(),
      std::lround(1.0 / (s.output.rate_hz * s.solver.frame_s)));
  session.add_observer(*recorder_);
}

nlohmann::json RunFolder::commit(
    const sim::Session& session, const sim::RunResult& r,
    const std::function<void(const std::filesystem::path&)>& before_commit) {
  if (recorder_) recorder_->commit();
  nlohmann::json j = write_run_outputs(session, r, dir_->path());
  if (before_commit) before_commit(dir_->path());
  dir_->commit(run_id("run", session.scenario()), "run");
  return j;
}

BatchResult run_batch(const Scenario& s, const fs::path& out_dir, const BatchOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunFolder folder(out_dir);   // refused before anything runs
  sim::HandlingMaps own_maps;  // used only when the caller gives none
  std::optional<sim::Session> session;
  if (opt.make_driver)
    session.emplace(s, opt.make_driver);
  else
    session.emplace(s, opt.handling_maps ? *opt.handling_maps : own_maps);
  for (sim::FrameObserver* o : opt.observers) session->add_observer(*o);
  folder.record(*session);
  auto last_progress = wall0;
  while (!session->done()) {
    session->step();
    checkpoint("simulation");
    if (opt.after_frame) opt.after_frame();
    if (opt.progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - wall0 > std::chrono::seconds(1) &&
          now - last_progress > std::chrono::milliseconds(500)) {
        last_progress = now;
        opt.progress({session->time_s(), session->state().distance_m(), session->progress()});
      }
    }
  }
  sim::RunResult r = session->finish();
  r.solver.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  nlohmann::json j = folder.commit(*session, r, opt.before_commit);
  return {std::move(r), std::move(j), out_dir};
}

}  // namespace iwdsim::io
