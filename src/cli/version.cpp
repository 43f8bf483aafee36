// `iwdsim --version` (docs/interface.md "Commands"): iwdsim's version, its build id and the
// versions of the libraries whose numbers a result depends on. Opens no window and no GL
// context: SDL's version is its compile-time macros and SDL_GetVersion, which needs no SDL_Init.
#include <fmt/format.h>

#include <sundials/sundials_config.h>
#include <sundials/sundials_version.h>

#include <array>

#include "cli/commands.hpp"
#include "io/build_info.hpp"

#ifdef IWDSIM_WINDOW
#include <SDL_version.h>
#endif

namespace iwdsim::cli {

std::string version_text() {
  std::array<char, 64> sundials{};
  if (SUNDIALSGetVersion(sundials.data(), static_cast<int>(sundials.size())) != 0)
    sundials[0] = '\0';
  std::string o = fmt::format("iwdsim {}\n", io::version());
  o += fmt::format("  build id   {}\n", io::build_id());
  o += fmt::format("  commit     {}\n", io::build_commit());
  o += fmt::format("  SUNDIALS   {} (built with {})\n", sundials[0] ? sundials.data() : "unknown",
                   SUNDIALS_VERSION);
#ifdef IWDSIM_WINDOW
  SDL_version linked{};
  SDL_GetVersion(&linked);
  o += fmt::format("  SDL        {}.{}.{} (built with {}.{}.{})\n", linked.major, linked.minor,
                   linked.patch, SDL_MAJOR_VERSION, SDL_MINOR_VERSION, SDL_PATCHLEVEL);
#else
  o += "  SDL        not in this build (IWDSIM_WINDOW=OFF)\n";
#endif
  o.pop_back();  // the last newline: CLI11 prints its own
  return o;
}

}  // namespace iwdsim::cli
