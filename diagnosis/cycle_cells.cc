#include "diagnosis/cycle_cells.h"

#include <algorithm>
#include <map>

namespace beltsim::diagnosis {

CycleCells cycle_cells(const std::vector<analysis::Series>& pads, const analysis::CycleClock& clock,
                       int bins)
{
  const int n_cells = static_cast<int>(pads.size()) * bins;
  // Per cycle and cell: sum and count.
  std::map<long, std::vector<std::pair<double, int>>> cycles;
  for (std::size_t p = 0; p < pads.size(); ++p) {
    const analysis::Series& s = pads[p];
    for (std::size_t i = 0; i < s.time.size(); ++i) {
      if (!clock.used(s.time[i]))
        continue;
      auto& row = cycles[clock.cycle(s.time[i])];
      if (row.empty())
        row.assign(n_cells, {0.0, 0});
      const int b = std::min(bins - 1, static_cast<int>(clock.phase(s.time[i]) * bins));
      auto& cell = row[p * bins + b];
      cell.first += s.value[i];
      ++cell.second;
    }
  }
  CycleCells out;
  out.pads = static_cast<int>(pads.size());
  out.bins = bins;
  for (const auto& [c, row] : cycles) {
    if (std::any_of(row.begin(), row.end(), [](const auto& cell) { return cell.second == 0; }))
      continue;
    std::vector<double> v(n_cells);
    for (int k = 0; k < n_cells; ++k)
      v[k] = row[k].first / row[k].second;
    out.cycle.push_back(c);
    out.time.push_back(clock.t_start + (c + 0.5) / clock.frequency);
    out.value.push_back(std::move(v));
  }
  return out;
}

CycleCells select_cycles(const CycleCells& cells, long first, long last)
{
  CycleCells out{cells.pads, cells.bins, {}, {}, {}};
  for (std::size_t r = 0; r < cells.rows(); ++r)
    if (cells.cycle[r] >= first && cells.cycle[r] < last) {
      out.cycle.push_back(cells.cycle[r]);
      out.time.push_back(cells.time[r]);
      out.value.push_back(cells.value[r]);
    }
  return out;
}

CycleCells select_pads(const CycleCells& cells, const std::vector<int>& keep)
{
  CycleCells out{static_cast<int>(keep.size()), cells.bins, cells.cycle, cells.time, {}};
  for (const std::vector<double>& row : cells.value) {
    std::vector<double> v;
    for (int p : keep)
      v.insert(v.end(), row.begin() + p * cells.bins, row.begin() + (p + 1) * cells.bins);
    out.value.push_back(std::move(v));
  }
  return out;
}

} // namespace beltsim::diagnosis
