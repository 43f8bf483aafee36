// Campaigns of the Python module (docs/python.md): campaign::run_campaign on threads with the GIL
// released, into a campaign folder as `iwdsim campaign` writes it (the package reads back its
// campaign.json and campaign.csv); optionally every job driven by a Python driver of its own.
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
/// The calling thread holds the GIL only for each poll, and waits for nothing while it holds it,
/// so the jobs' Python drivers, which take the GIL for each frame, cannot deadlock with it.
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

/// The description of a campaign's Python driver factory `make` ("python NAME", NAME its
/// __name__, or its type's for a callable object without one): what campaign-state.json keeps.
std::string factory_description(const py::object& make) {
  const py::object name = py::getattr(make, "__name__", py::none());
  if (py::isinstance<py::str>(name)) return "python " + name.cast<std::string>();
  return "python " + py::str(py::type::of(make).attr("__name__")).cast<std::string>();
}

/// Every job's driver from the Python callable `make`: make(scenario), under the GIL on the job's
/// thread, must give an object with input(observation) (a PyDriver). Copies of the factory share
/// one reference to `make`, given back under the GIL by the last of them.
campaign::JobDriverFactory job_driver_factory(const py::object& make) {
  if (!PyCallable_Check(make.ptr()))
    throw py::type_error("driver: found " + py::repr(make).cast<std::string>() +
                         "; allowed a callable taking the job's Scenario and returning an "
                         "object with a method input(observation) (a class, a function)");
  const std::shared_ptr<py::object> held(new py::object(make), [](py::object* p) {
    py::gil_scoped_acquire gil;
    delete p;
  });
  return [held](const sim::Scenario& s, const core::VehicleModel&,
                const std::shared_ptr<const core::Route>&) -> std::unique_ptr<core::Driver> {
    py::gil_scoped_acquire gil;
    py::object d = (*held)(std::make_shared<sim::Scenario>(s));
    if (!py::hasattr(d, "input"))
      throw py::type_error("driver(scenario): returned " + py::repr(d).cast<std::string>() +
                           "; allowed an object with a method input(observation)");
    return std::make_unique<PyDriver>(std::move(d));
  };
}

}  // namespace

void bind_campaign(py::module_& m) {
  m.def(
      "_campaign",
      [](const std::string& plan_file, const std::string& out, int jobs, bool keep_runs,
         const py::object& driver) {
        if (jobs < 1)
          throw py::value_error("jobs: found " + std::to_string(jobs) +
                                "; allowed a whole number >= 1");
        campaign::CampaignOptions opt;
        opt.threads = jobs;
        opt.keep_runs = keep_runs;
        if (!driver.is_none()) {
          opt.make_driver = job_driver_factory(driver);
          opt.driver = factory_description(driver);
        }
        return without_gil([&] {
          return watched([&] {
            const campaign::Plan plan = campaign::load_plan(plan_file);
            campaign::run_campaign(plan, out, opt);
            return static_cast<long>(plan.jobs());
          });
        });
      },
      py::arg("plan"), py::arg("out"), py::arg("jobs") = 1, py::arg("keep_runs") = false,
      py::arg("driver") = py::none());
}

}  // namespace iwdsim::python
