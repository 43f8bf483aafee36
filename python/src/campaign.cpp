// Campaigns of the Python module (docs/python.md): campaign::run_campaign on threads with the GIL
// released, into a campaign folder as `iwdsim campaign` writes it (the package reads back its
// campaign.json and campaign.csv).
#include <filesystem>

#include "campaign/campaign.hpp"
#include "campaign/plan.hpp"
#include "common.hpp"

namespace iwdsim::python {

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
        // After each job, from the thread that finished it: the interpreter's signals (only the
        // main thread's poll sees them).
        opt.progress = [](const campaign::CampaignProgress&) {
          py::gil_scoped_acquire gil;
          poll_signals();
        };
        return without_gil([&] {
          const campaign::Plan plan = campaign::load_plan(plan_file);
          campaign::run_campaign(plan, out, opt);
          return static_cast<long>(plan.jobs());
        });
      },
      py::arg("plan"), py::arg("out"), py::arg("jobs") = 1, py::arg("keep_runs") = false);
}

}  // namespace iwdsim::python
