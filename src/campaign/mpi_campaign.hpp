// A campaign across machines (docs/campaigns.md "MPI"): under `mpirun -n K iwdsim campaign`,
// rank 0 owns the folder and hands jobs out one at a time to ranks 1..K−1 as they ask, writes
// each record as it comes back, and aggregates as a run on threads does: the same bytes as -j 1.
#pragma once

#include <filesystem>

#include "campaign/campaign.hpp"

namespace iwdsim::campaign {

/// True when this process was started by an MPI launcher (mpirun, srun with PMI): then the
/// campaign runs over MPI. Always false in a build without MPI (IWDSIM_MPI=OFF).
bool mpi_launched();

/// True when an MPI launcher's variables are set, in any build (a build without MPI refuses
/// to run a campaign so, instead of running it once per rank).
bool started_by_mpi_launcher();

/// This process's rank and the number of ranks (after mpi_init).
int mpi_rank();
int mpi_size();

/// Initialises MPI (MPI_Init_thread, serialised calls from one thread); finalised at exit.
void mpi_init(int& argc, char**& argv);

/// Ends the other ranks at once (MPI_Abort) with `status`: after an error on one rank.
[[noreturn]] void mpi_abort(int status);

/// Runs the campaign over MPI: rank 0 dispatches (and, with one rank, runs the jobs on
/// `opt.threads` threads); the other ranks run one job at a time. Every rank has loaded the plan.
void run_campaign_mpi(const Plan& plan, const std::filesystem::path& dir,
                      const CampaignOptions& opt);

}  // namespace iwdsim::campaign
