// Turns the core's and io's exceptions into the exit statuses of docs/interface.md.
#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "cli/commands.hpp"
#include "io/diagnostics.hpp"
#include "io/interrupt.hpp"
#include "io/route_export.hpp"

namespace iwdsim::cli {

void print_numerical_failure(const core::NumericalError& e) {
  // A test's failure (before the run) is told as the test's: its time, state and inputs are not
  // the run's.
  const bool test = !e.test.empty();
  if (test)
    fmt::print(stderr,
               "error: numerical failure in {}, at t = {:.6f} s of that test (before the run "
               "started): {}\n",
               e.test, e.t_s, e.what());
  else
    fmt::print(stderr, "error: numerical failure at t = {:.6f} s: {}\n", e.t_s, e.what());
  const char* whose = test ? "the test's " : "";
  const core::StateView y = e.view();
  fmt::print(stderr,
             "  {}state: vx = {:.6g} m/s, vy = {:.6g} m/s, yaw rate = {:.6g} rad/s, x = {:.6g} m, "
             "y = {:.6g} m, yaw = {:.6g} rad, s = {:.6g} m\n",
             whose, y.vx_mps(), y.vy_mps(), y.yaw_rate_radps(), y.x_m(), y.y_m(), y.yaw_rad(),
             y.distance_m());
  std::string w;
  for (int i = 0; i < y.n_wheels(); ++i) w += fmt::format(" {:.6g}", y.wheel_omega_radps(i));
  fmt::print(stderr, "  {}wheel speeds [rad/s]:{}\n", whose, w);
  fmt::print(stderr, "  {}last inputs: h = {:.6g}, steer_wheel_rad = {:.6g}, brake = {:.6g}\n",
             whose, e.input.motor_command, e.input.steer_wheel_rad, e.input.brake);
  if (test)
    fmt::print(stderr,
               "  the run itself did not start: the vehicle fails the driver's test manoeuvres "
               "on a flat road (docs/model.md §7)\n");
  fmt::print(stderr, "  no output was written\n");
}

int guarded(const std::function<int()>& body) {
  try {
    const int status = body();
    // A signal that came after the result was swapped in: the result is whole, the status
    // still says the command was interrupted.
    return io::interrupt_signal() != 0 ? 128 + io::interrupt_signal() : status;
  } catch (const io::Interrupted& e) {
    fmt::print(stderr, "iwdsim: {}: stopped; earlier results were left as they were\n", e.what());
    return e.exit_status();
  } catch (const io::InputError& e) {
    std::fputs(e.diagnostics().to_string().c_str(), stderr);
    return kExitBadInput;
  } catch (const core::NumericalError& e) {
    print_numerical_failure(e);
    return kExitNumerical;
  } catch (const io::NonFiniteRouteValue& e) {
    fmt::print(stderr, "error: numerical failure: {}\n", e.what());
    return kExitNumerical;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitFailure;
  }
}

}  // namespace iwdsim::cli
