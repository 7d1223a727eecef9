# Unit tests of the time-series reductions, against analytic signals.
foreach(t phase_average spectrum profile_summary series cycle_statistics)
  beltsim_test(analysis_${t}_test SOURCES ${t}_test.cc LIBS beltsim_analysis)
endforeach()
