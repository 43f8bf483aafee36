// Campaigns of the Python module (docs/python.md): campaign::run_campaign on threads with the GIL
// released, into a campaign folder as `iwdsim campaign` writes it (the package reads back its
// campaign.json and campaign.csv).
#include <chrono>
#include <filesystem>
#include <future>
#include <thread>

#include "campaign/campaign.hpp"
#include "campaign/plan.hpp"
#include "common.hpp"

namespace iwdsim::python {

namespace {

/// Runs `f` on a thread of its own while the calling thread (without the GIL) polls the
/// interpreter's signals every 50 ms, so that Ctrl-C stops the campaign at its next checkpoint
/// (every frame of every job) rather than after a job of the main thread; f's exception passes.
template <typename F>
auto watched(F f) -> decltype(f()) {
  std::packaged_task<decltype(f())()> task(std::move(f));
  auto result = task.get_future();
  std::thread worker(std::move(task));
  while (result.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
    py::gil_scoped_acquire gil;
    poll_signals();
  }
  worker.join();
  return result.get();
}

}  // namespace

void bind_campaign(py::module_& m) {
  m.def(
      "_campaign",
      [](const std::string& plan_file, const std::string& out, int jobs, bool keep_runs) {
        if (jobs < 1)
          throw py::value_error("jobs: found " + std::to_string(jobs) +
                                "; allowed a whole number >= 1");
        campaign::CampaignOptions opt;
        opt.threads = jobs;
        opt.keep_runs = keep_runs;
        return without_gil([&] {
          return watched([&] {
            const campaign::Plan plan = campaign::load_plan(plan_file);
            campaign::run_campaign(plan, out, opt);
            return static_cast<long>(plan.jobs());
          });
        });
      },
      py::arg("plan"), py::arg("out"), py::arg("jobs") = 1, py::arg("keep_runs") = false);
}

}  // namespace iwdsim::python
