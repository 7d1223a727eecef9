# analysis: reductions of plain time series (phase averages, spectra, profile summaries).  The
# standard library only, so that any run, recording or command can link it.
beltsim_plain_library(beltsim_analysis SOURCES
  cycle_statistics.cc
  phase_average.cc
  profile_summary.cc
  series.cc
  spectrum.cc
)
