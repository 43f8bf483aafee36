// Turns the core's and io's exceptions into the exit statuses of docs/interface.md.
#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "cli/commands.hpp"
#include "io/diagnostics.hpp"
#include "io/interrupt.hpp"

namespace iwdsim::cli {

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
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitFailure;
  }
}

}  // namespace iwdsim::cli
