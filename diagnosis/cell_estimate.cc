#include "diagnosis/cell_estimate.h"

#include "diagnosis/distributions.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace beltsim::diagnosis {
namespace {

struct Slope
{
  double value = 0.0;
  double variance = 0.0;
};

// Least-squares slope of y over t and its variance s^2 / Sxx.
Slope regression_slope(const std::vector<double>& t, const std::vector<double>& y)
{
  const std::size_t n = t.size();
  const double tm = std::accumulate(t.begin(), t.end(), 0.0) / n;
  const double ym = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (t[i] - tm) * (t[i] - tm);
    sxy += (t[i] - tm) * (y[i] - ym);
  }
  if (n < 3 || sxx <= 0.0)
    return {0.0, 0.0};
  const double b = sxy / sxx;
  double sse = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = y[i] - ym - b * (t[i] - tm);
    sse += e * e;
  }
  return {b, sse / (n - 2) / sxx};
}

// Mean and variance of the mean of each cell over the rows, and each row's pad means.
struct RowStatistics
{
  std::vector<double> mean, variance_of_mean;
};

RowStatistics row_statistics(const CycleCells& cells, const std::vector<std::size_t>& rows)
{
  const std::size_t n_cells = static_cast<std::size_t>(cells.pads) * cells.bins;
  const double n = static_cast<double>(rows.size());
  RowStatistics s{std::vector<double>(n_cells, 0.0), std::vector<double>(n_cells, 0.0)};
  for (std::size_t r : rows)
    for (std::size_t k = 0; k < n_cells; ++k)
      s.mean[k] += cells.value[r][k] / n;
  if (rows.size() < 2)
    return s;
  for (std::size_t r : rows)
    for (std::size_t k = 0; k < n_cells; ++k) {
      const double d = cells.value[r][k] - s.mean[k];
      s.variance_of_mean[k] += d * d / (n - 1) / n;
    }
  return s;
}

// Per pad: the cycle mean of every row over its bins, and its regression on cycle time.
std::vector<Slope> drifts(const CycleCells& cells, const std::vector<std::size_t>& rows)
{
  std::vector<Slope> out;
  for (int p = 0; p < cells.pads; ++p) {
    std::vector<double> t, y;
    for (std::size_t r : rows) {
      const auto first = cells.value[r].begin() + p * cells.bins;
      t.push_back(cells.time[r]);
      y.push_back(std::accumulate(first, first + cells.bins, 0.0) / cells.bins);
    }
    out.push_back(regression_slope(t, y));
  }
  return out;
}

std::vector<std::size_t> all_rows(const CycleCells& cells)
{
  std::vector<std::size_t> rows(cells.rows());
  std::iota(rows.begin(), rows.end(), 0);
  return rows;
}

} // namespace

CellEstimate recording_estimate(const CycleCells& cells, const std::vector<std::size_t>& rows)
{
  if (rows.size() < 3)
    throw std::invalid_argument("a recording needs at least 3 complete cycles, found " +
                                std::to_string(rows.size()));
  const RowStatistics s = row_statistics(cells, rows);
  CellEstimate out{
      s.mean, s.variance_of_mean, std::vector<double>(s.mean.size() + cells.pads), {}, {}};
  const int half = variance_smoothing_bins / 2;
  for (int p = 0; p < cells.pads; ++p)
    for (int b = 0; b < cells.bins; ++b) {
      double sum = 0.0;
      for (int j = -half; j <= half; ++j)
        sum += s.variance_of_mean[p * cells.bins + (b + j + cells.bins) % cells.bins];
      out.variance[p * cells.bins + b] = sum / (2 * half + 1);
    }
  for (const Slope& d : drifts(cells, rows)) {
    out.mean.push_back(d.value);
    out.variance.push_back(d.variance);
  }
  return out;
}

CellEstimate recording_estimate(const CycleCells& cells)
{
  return recording_estimate(cells, all_rows(cells));
}

CellEstimate simulation_estimate(const std::vector<CycleCells>& seeds)
{
  if (seeds.empty())
    throw std::invalid_argument("simulation_estimate: no seeds");
  const int pads = seeds.front().pads, bins = seeds.front().bins;
  const std::size_t n_cells = static_cast<std::size_t>(pads) * bins;
  const double m = static_cast<double>(seeds.size());
  std::vector<RowStatistics> per_seed;
  std::vector<std::vector<Slope>> seed_drifts;
  for (const CycleCells& s : seeds) {
    if (s.rows() < 3)
      throw std::invalid_argument("a simulation needs at least 3 complete cycles, found " +
                                  std::to_string(s.rows()));
    per_seed.push_back(row_statistics(s, all_rows(s)));
    seed_drifts.push_back(drifts(s, all_rows(s)));
  }
  CellEstimate out{std::vector<double>(n_cells + pads, 0.0),
                   std::vector<double>(n_cells + pads, 0.0),
                   std::vector<double>(n_cells + pads, 0.0),
                   {},
                   {}};
  for (const RowStatistics& s : per_seed)
    for (std::size_t k = 0; k < n_cells; ++k)
      out.mean[k] += s.mean[k] / m;
  for (const auto& d : seed_drifts)
    for (int p = 0; p < pads; ++p)
      out.mean[n_cells + p] += d[p].value / m;
  // Seed-to-seed spreads pooled over the pads: with three seeds one pad's spread has two
  // degrees of freedom, and a z-score divided by such a spread has no variance.  Offsets and
  // the rest pool relative to the square of the pads' levels, swing scales (relative already)
  // as they are.
  out.swing_packing.assign(pads, 0.0);
  out.swing_loading.assign(n_cells + pads, 0.0);
  std::vector<double> between(pads, 0.0), within(pads, 0.0), level(pads, 0.0), shape(pads, 0.0);
  double between_sum = 0.0, rest_sum = 0.0, swing_sum = 0.0, within_sum = 0.0, level_sum = 0.0,
         within_swing_sum = 0.0;
  for (int p = 0; p < pads; ++p) {
    double pad_mean = 0.0;
    for (int b = 0; b < bins; ++b)
      pad_mean += out.mean[p * bins + b] / bins;
    double a2 = 0.0;
    for (int b = 0; b < bins; ++b) {
      const std::size_t k = p * bins + b;
      out.swing_loading[k] = out.mean[k] - pad_mean;
      a2 += out.swing_loading[k] * out.swing_loading[k];
      level[p] += out.mean[k] * out.mean[k] / bins;
      for (const RowStatistics& s : per_seed) {
        if (m > 1)
          between[p] += (s.mean[k] - out.mean[k]) * (s.mean[k] - out.mean[k]) / (m - 1) / bins;
        within[p] += s.variance_of_mean[k] / m / bins;
      }
    }
    shape[p] = a2 / bins;
    // The swing scale of cells x about cells ref: their difference projected on the loading.
    const auto swing_scale = [&](const std::vector<double>& x, const std::vector<double>& ref) {
      double beta = 0.0;
      for (int b = 0; b < bins && a2 > 0.0; ++b) {
        const std::size_t k = p * bins + b;
        beta += (x[k] - ref[k]) * out.swing_loading[k] / a2;
      }
      return beta;
    };
    double swing = 0.0, rest = 0.0;
    // The cycle-to-cycle part of a seed's swing scale, from each cycle's own: it keeps the
    // correlation between bins (AR noise) that the cells' variances leave out.
    for (std::size_t si = 0; si < seeds.size(); ++si) {
      const CycleCells& c = seeds[si];
      const double rows = static_cast<double>(c.rows());
      double b_sum = 0.0, b_sq = 0.0;
      for (const std::vector<double>& row : c.value) {
        const double beta = swing_scale(row, per_seed[si].mean);
        b_sum += beta;
        b_sq += beta * beta;
      }
      within_swing_sum += (b_sq - b_sum * b_sum / rows) / (rows - 1.0) / rows / m / pads;
    }
    for (const RowStatistics& s : per_seed) {
      const double beta = swing_scale(s.mean, out.mean);
      double alpha = 0.0;
      for (int b = 0; b < bins; ++b)
        alpha += (s.mean[p * bins + b] - out.mean[p * bins + b]) / bins;
      for (int b = 0; b < bins; ++b) {
        const std::size_t k = p * bins + b;
        const double e = s.mean[k] - out.mean[k] - alpha - beta * out.swing_loading[k];
        rest += m > 1 && bins > 2 ? e * e / (m - 1) / (bins - 2) : 0.0;
      }
      swing += m > 1 ? beta * beta / (m - 1) : 0.0;
    }
    between_sum += between[p];
    rest_sum += rest;
    swing_sum += swing / pads;
    within_sum += within[p];
    level_sum += level[p];
  }
  // Swing scales enter only where the seeds show them beyond their cycle noise (an F pre-test
  // at 5 %): the estimate's own noise would otherwise hide a gain or under-travel in a rig
  // whose packings all swing alike.
  double cycle_dof = 0.0;
  for (const CycleCells& s : seeds)
    cycle_dof += pads * (s.rows() - 1.0);
  const bool swings_differ =
      m > 1 && within_swing_sum > 0.0 &&
      f_survival(swing_sum / within_swing_sum, pads * (m - 1.0), cycle_dof) < 0.05;
  const double swing_packing = swings_differ ? std::max(0.0, swing_sum - within_swing_sum) : 0.0;
  // The seeds' spread per bin, less its cycle part, is offset + swing + rest: the offset is
  // what the other two leave (as one term before the swing had its own).
  double swing_part = 0.0;
  for (int p = 0; p < pads; ++p)
    swing_part += swing_packing * shape[p];
  const double rest_sum_net = std::max(0.0, rest_sum - within_sum);
  const double offset_net = std::max(0.0, between_sum - within_sum - swing_part - rest_sum_net);
  // The seeds' mean errs by a packing's offset and swing over m as well, shared by the pad's
  // cells like the recording's own: both enter the shared terms, (1 + 1/m) times a packing's.
  // Only the rest and the cycle noise of the mean are the cells' own.
  const double per_cell = std::max(0.0, between_sum - offset_net - swing_part);
  const double shared = m > 1 ? 1.0 + 1.0 / m : 1.0;
  for (int p = 0; p < pads; ++p) {
    const double share = level_sum > 0.0 ? level[p] / level_sum : 1.0 / pads;
    out.swing_packing[p] = shared * swing_packing;
    const double rest = share * rest_sum_net;
    for (int b = 0; b < bins; ++b) {
      const std::size_t k = p * bins + b;
      out.variance[k] = std::max(share * per_cell, within[p]) / m + rest;
      out.packing[k] = shared * share * offset_net;
    }
    double drift_between = 0.0, drift_within = 0.0;
    for (const auto& d : seed_drifts) {
      if (m > 1)
        drift_between +=
            (d[p].value - out.mean[n_cells + p]) * (d[p].value - out.mean[n_cells + p]) / (m - 1);
      drift_within += d[p].variance / m;
    }
    out.variance[n_cells + p] = std::max(drift_between, drift_within) / m;
    out.packing[n_cells + p] = std::max(0.0, drift_between - drift_within);
  }
  return out;
}

} // namespace beltsim::diagnosis
