#include "output/pvd_collection.h"

#include "output/atomic_file.h"

#include <sstream>

namespace beltsim::output {

void PvdCollection::add(double time, const std::string& file)
{
  entries_.push_back({time, file});
  std::ostringstream out;
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n"
         "  <Collection>\n";
  for (const Entry& e : entries_)
    out << "    <DataSet timestep=\"" << e.time << "\" part=\"0\" file=\"" << e.file << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  write_file_atomically(target_, out.str());
}

} // namespace beltsim::output
