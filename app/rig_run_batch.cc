#include "app/rig_run_batch.h"

#include "dem/system/interrupt.h"

#include <algorithm>
#include <mpi.h>
#include <sstream>
#include <stdexcept>

namespace beltsim::app {
namespace {

enum Outcome : int
{
  done = 0,
  interrupted = 1,
  failed = 2
};

void broadcast(std::string& bytes, int root)
{
  std::uint64_t n = bytes.size();
  MPI_Bcast(&n, 1, MPI_UINT64_T, root, MPI_COMM_WORLD);
  bytes.resize(n);
  // In pieces: MPI counts are ints, and a 10 mm rig's packing is megabytes.
  constexpr std::size_t piece = std::size_t{1} << 30;
  for (std::size_t at = 0; at < n; at += piece)
    MPI_Bcast(bytes.data() + at, static_cast<int>(std::min<std::uint64_t>(piece, n - at)), MPI_CHAR,
              root, MPI_COMM_WORLD);
}

} // namespace

void RigRunBatch::add(Run run, std::string* keep)
{
  entries_.push_back({std::move(run), keep});
}

std::vector<RigRun> RigRunBatch::run()
{
  std::vector<Entry> entries = std::move(entries_);
  entries_.clear();
  std::vector<RigRun> results;
  finished_ = 0;
  if (ranks_ <= 1) {
    for (const Entry& e : entries) {
      results.push_back(e.run(e.keep));
      ++finished_;
    }
    return results;
  }
  const std::size_t first_rank = next_rank_;
  next_rank_ = (next_rank_ + entries.size()) % static_cast<std::size_t>(ranks_);
  auto owner = [&](std::size_t i) { return static_cast<int>((first_rank + i) % ranks_); };
  std::vector<std::string> bytes(entries.size());
  int outcome = done;
  std::string message;
  for (std::size_t i = 0; i < entries.size() && outcome == done; ++i) {
    if (owner(i) != rank_)
      continue;
    try {
      std::string packing;
      const RigRun r = entries[i].run(entries[i].keep ? &packing : nullptr);
      bytes[i] = rig_run_bytes(r, packing);
      ++finished_;
    } catch (const dem::Interrupted&) {
      outcome = interrupted;
    } catch (const std::exception& e) {
      outcome = failed;
      message = "rank " + std::to_string(rank_) + ": " + e.what();
    }
  }
  // Every rank learns the worst outcome before any waits for another's results.
  int worst = outcome;
  MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (worst == interrupted) {
    unsigned long long finished = finished_;
    MPI_Allreduce(MPI_IN_PLACE, &finished, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    finished_ = finished;
    dem::InterruptGuard::request(); // the ranks not signalled exit as interrupted too
    throw dem::Interrupted();
  }
  if (worst == failed) {
    int first = outcome == failed ? rank_ : ranks_;
    MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    broadcast(message, first);
    throw std::runtime_error(message);
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    broadcast(bytes[i], owner(i));
    results.push_back(rig_run_from_bytes(bytes[i], entries[i].keep));
  }
  return results;
}

} // namespace beltsim::app
