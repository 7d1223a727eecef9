#pragma once
// Independent runs of the rig case shared among the MPI ranks (`mpirun -np N beltsim diagnose`):
// each run whole on one rank with the serial DEM, so that its result is the serial run's at any
// rank count, and every run's pads and kept packing afterwards on every rank.  A diagnosis's
// runs are independent packings and materials; spreading them costs one broadcast per run,
// where splitting each run into slabs would exchange halos every step of a small rig.

#include "app/rig_case.h"

#include <functional>
#include <string>
#include <vector>

namespace beltsim::app {

class RigRunBatch
{
public:
  // One run: it returns its pads and, when `keep` is set, stores its filled rig there
  // (PackingSource::keep).
  using Run = std::function<RigRun(std::string* keep)>;

  // This process's MPI rank of `ranks`.
  RigRunBatch(int rank, int ranks) : rank_(rank), ranks_(ranks) {}

  // `keep`, when set, receives the run's filled rig on every rank.
  void add(Run run, std::string* keep = nullptr);
  // Runs the added runs, in turn over the ranks (continuing where the last batch stopped, so
  // that batches of one run each share the ranks too), and returns each run's result on every
  // rank, in the order added; then the batch is empty.  If a run throws on one rank, every rank
  // throws: dem::Interrupted after Ctrl-C, else std::runtime_error with that run's message.
  std::vector<RigRun> run();
  // How many runs of the last batch finished on all ranks before it was interrupted.
  std::size_t finished_before_interrupt() const { return finished_; }

private:
  struct Entry
  {
    Run run;
    std::string* keep;
  };
  int rank_, ranks_;
  std::size_t next_rank_ = 0;
  std::size_t finished_ = 0;
  std::vector<Entry> entries_;
};

} // namespace beltsim::app
