#include "app/rig_run_cache.h"

#include "dem/core/binary_archive.h"
#include "dem/core/byte_hash.h"
#include "output/atomic_file.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

namespace beltsim::app {
namespace {

const std::string tag = "beltsim rig run cache 1";

// The running binary's fingerprint: a rebuild may change any run's last digit.  Empty if it
// cannot be read.
std::string binary_fingerprint()
{
  std::ifstream in("/proc/self/exe", std::ios::binary);
  if (!in)
    return {};
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(dem::fnv1a(bytes)));
  return hex;
}

} // namespace

RigRunCache::RigRunCache(std::filesystem::path dir, const std::string& case_text, int threads)
    : dir_(std::move(dir))
{
  if (dir_.empty())
    return;
  const std::string binary = binary_fingerprint();
  if (binary.empty()) {
    std::cerr << "diagnose: the run cache is off: this binary cannot be read to fingerprint it\n";
    dir_.clear();
    return;
  }
  identity_ = "binary " + binary + "\nthreads " + std::to_string(threads) + "\n" + case_text;
}

RigRun RigRunCache::run(const std::string& what, std::string* keep,
                        const std::function<RigRun(std::string*)>& simulate) const
{
  if (dir_.empty())
    return simulate(keep);
  const std::string description = identity_ + "\nrun: " + what;
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.run",
                static_cast<unsigned long long>(dem::fnv1a(description)));
  const std::filesystem::path file = dir_ / name;
  if (std::ifstream in(file, std::ios::binary); in) {
    try {
      dem::InputArchive a(in);
      a.expect_tag(tag);
      if (a.get_string() == description) { // else another run with the same fingerprint
        RigRun r = rig_run_from_bytes(a.get_string(), keep);
        r.reused = true;
        std::cerr << "diagnose: " << what << ": from the run cache " << file.string() << "\n";
        return r;
      }
    } catch (const std::exception& e) {
      std::cerr << "diagnose: " << file.string() << " is not a cached run (" << e.what()
                << "); simulating it again\n";
    }
  }
  RigRun r = simulate(keep);
  const std::string packing = keep ? *keep : std::string();
  try {
    std::filesystem::create_directories(dir_);
    std::ostringstream out(std::ios::binary);
    dem::OutputArchive a(out);
    a.put_tag(tag);
    a.put_string(description);
    a.put_string(rig_run_bytes(r, packing));
    output::write_file_atomically(file, std::move(out).str());
  } catch (const std::exception& e) {
    std::cerr << "diagnose: the run is not cached: " << e.what() << "\n";
  }
  return r;
}

} // namespace beltsim::app
