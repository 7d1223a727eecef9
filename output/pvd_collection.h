#pragma once
// A ParaView collection (.pvd) of time steps.  It is rewritten atomically after every added
// file, so an interrupted run leaves a collection that lists exactly the files written.

#include <filesystem>
#include <string>
#include <vector>

namespace beltsim::output {

class PvdCollection
{
public:
  explicit PvdCollection(std::filesystem::path target) : target_(std::move(target)) {}

  // Adds `file` (relative to the collection's folder) at `time` [s], then rewrites the .pvd.
  void add(double time, const std::string& file);
  std::size_t size() const { return entries_.size(); }

private:
  struct Entry
  {
    double time;
    std::string file;
  };
  std::filesystem::path target_;
  std::vector<Entry> entries_;
};

} // namespace beltsim::output
