// A campaign across machines over MPI (docs/campaigns.md "MPI").
#include "campaign/mpi_campaign.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#include "io/interrupt.hpp"

#ifdef IWDSIM_MPI
#include <mpi.h>
#endif

namespace iwdsim::campaign {

bool started_by_mpi_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

bool mpi_launched() {
#ifdef IWDSIM_MPI
  return started_by_mpi_launcher();
#else
  return false;
#endif
}

#ifdef IWDSIM_MPI

namespace {

enum Tag : int {
  kAsk = 1,     ///< worker → 0: ready for a job; payload: the record of its last job, or empty
  kJob = 2,     ///< 0 → worker: job number to run, or −1: no more
  kFailed = 3,  ///< worker → 0: a job threw; payload: what
};

void send_text(const std::string& s, int dest, int tag) {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

/// Receives a text message that has been probed.
std::string recv_text(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_CHAR, &n);
  std::string s(static_cast<std::size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return s;
}

void worker(const Plan& plan) {
  sim::HandlingMaps maps;
  std::string last;  // the record of the job just done
  for (;;) {
    send_text(last, 0, kAsk);
    long long job = -1;
    MPI_Recv(&job, 1, MPI_LONG_LONG, 0, kJob, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (job < 0) return;
    try {
      last = to_record(run_job(plan, job_at(plan, static_cast<std::size_t>(job)), maps)).dump();
    } catch (const std::exception& e) {
      send_text(fmt::format("job {}: {}", job, e.what()), 0, kFailed);
      return;
    }
  }
}

void dispatcher(const Plan& plan, const std::filesystem::path& dir, const CampaignOptions& opt) {
  CampaignDir folder(plan, dir, opt.shard);
  JobRecorder jobs(folder, opt);
  const std::vector<std::size_t>& todo = jobs.todo();
  const int workers = mpi_size() - 1;
  std::size_t next = 0;
  int stopped = 0;
  while (stopped < workers) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      if (io::interrupt_signal() != 0) mpi_abort(128 + io::interrupt_signal());
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    const std::string text = recv_text(st);
    if (st.MPI_TAG == kFailed)
      throw std::runtime_error(fmt::format("rank {}: {}", st.MPI_SOURCE, text));
    if (!text.empty())
      jobs.record(from_record(
          io::parse_json_text(text, {fmt::format("the record rank {} sent", st.MPI_SOURCE),
                                     "a job record as iwdsim campaign's ranks send it", ""})
              .root()));
    long long job = -1;
    if (next < todo.size()) job = static_cast<long long>(todo[next++]);
    if (job < 0) ++stopped;
    MPI_Send(&job, 1, MPI_LONG_LONG, st.MPI_SOURCE, kJob, MPI_COMM_WORLD);
  }
  jobs.finish(plan);
}

}  // namespace

static bool initialised() {
  int flag = 0;
  MPI_Initialized(&flag);
  return flag != 0;
}

int mpi_rank() {
  int r = 0;
  if (!initialised()) return 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int mpi_size() {
  int n = 1;
  if (!initialised()) return 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

void mpi_init(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  std::atexit([] {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) MPI_Finalize();
  });
}

void mpi_abort(int status) {
  if (initialised()) MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

void run_campaign_mpi(const Plan& plan, const std::filesystem::path& dir,
                      const CampaignOptions& opt) {
  if (mpi_size() == 1) {
    run_campaign(plan, dir, opt);
    return;
  }
  if (mpi_rank() == 0)
    dispatcher(plan, dir, opt);
  else
    worker(plan);
}

#else  // without MPI: never launched by it

int mpi_rank() {
  return 0;
}
int mpi_size() {
  return 1;
}
void mpi_init(int&, char**&) {}
void mpi_abort(int status) {
  std::exit(status);
}
void run_campaign_mpi(const Plan& plan, const std::filesystem::path& dir,
                      const CampaignOptions& opt) {
  run_campaign(plan, dir, opt);
}

#endif

}  // namespace iwdsim::campaign
