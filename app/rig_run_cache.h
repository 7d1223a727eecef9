#pragma once
// Runs of the rig case kept on disk by what defines them (`diagnosis/run cache`): a diagnosis of
// another recording of the same case, or one interrupted and started again, reuses the runs it
// already has instead of simulating them again.  A run is found by the fingerprint of its whole
// description: the case's parameters, what the run changes, the thread count and the beltsim
// binary itself, so that another case, another thread count or a rebuild never reuses a run
// that would come out differently.

#include "app/rig_case.h"

#include <filesystem>
#include <functional>
#include <string>

namespace beltsim::app {

class RigRunCache
{
public:
  // `dir` empty: no cache, every run is simulated.  `case_text` describes the case (its
  // parameters as a .prm), `threads` the DEM threads a run uses.
  RigRunCache(std::filesystem::path dir, const std::string& case_text, int threads);

  // The run that `what` describes (with the case), from the cache if it holds it (`reused` set),
  // else simulated by `simulate` and stored.  `keep` as in PackingSource.  A cache file that
  // cannot be read or written is reported on stderr and the run simulated.
  RigRun run(const std::string& what, std::string* keep,
             const std::function<RigRun(std::string*)>& simulate) const;

private:
  std::filesystem::path dir_;
  std::string identity_; // the case, the threads and the binary's fingerprint
};

} // namespace beltsim::app
