// Turns the core's and io's exceptions into the exit statuses of docs/interface.md.
#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "cli/commands.hpp"
#include "io/diagnostics.hpp"

namespace iwdsim::cli {

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const io::InputError& e) {
    std::fputs(e.diagnostics().to_string().c_str(), stderr);
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitFailure;
  }
}

}  // namespace iwdsim::cli
