// iwdsim command line (docs/interface.md): one executable, one sub-command per file in src/cli.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "campaign/mpi_campaign.hpp"
#include "cli/commands.hpp"
#include "io/interrupt.hpp"

int main(int argc, char** argv) {
  // SIGINT and SIGTERM end a run at its next checkpoint, removing its temporary files (before
  // SDL_Init, which keeps a handler it finds).
  iwdsim::io::install_interrupt_handlers();
  // The checkpoints' test hooks, which tests that run this executable ask for in its environment
  // (io/interrupt.hpp).
  iwdsim::io::set_checkpoint_hooks(iwdsim::io::checkpoint_hooks_from_environment());
  // Started by mpirun: a campaign over MPI (docs/campaigns.md); before the arguments are read.
  if (iwdsim::campaign::mpi_launched()) iwdsim::campaign::mpi_init(argc, argv);
  CLI::App app{"iwdsim — simulator of wheeled vehicles with individual electric wheel drive"};
  app.set_version_flag(
      "--version", [] { return iwdsim::cli::version_text(); },
      "Print the version, the build id and the library versions, and exit");
  app.require_subcommand(1);
  int status = iwdsim::cli::kExitOk;
  // sub-commands are registered here, one line each
  iwdsim::cli::register_run(app, status);
  iwdsim::cli::register_check(app, status);
  iwdsim::cli::register_report(app, status);
  iwdsim::cli::register_route(app, status);
  iwdsim::cli::register_road(app, status);
  iwdsim::cli::register_campaign(app, status);
  iwdsim::cli::register_size(app, status);
#ifdef IWDSIM_WINDOW
  iwdsim::cli::register_drive(app, status);
  iwdsim::cli::register_devices(app, status);
#else
  // A build without the window says so, instead of not knowing the commands.
  for (const char* name : {"drive", "devices"}) {
    CLI::App* c = app.add_subcommand(name, "Not in this build (IWDSIM_WINDOW=OFF)");
    c->allow_extras();
    c->callback([&status, name] {
      std::fprintf(stderr,
                   "error: iwdsim %s: this iwdsim was built without the window (CMake option "
                   "IWDSIM_WINDOW=OFF); rebuild with it on, or run the scenario in batch with "
                   "`iwdsim run`\n",
                   name);
      status = iwdsim::cli::kExitBadInput;
    });
  }
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : iwdsim::cli::kExitBadInput;
  }
  return status;
}
