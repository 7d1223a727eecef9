# The diagnosis on synthetic traces whose truth is known, and its parts against exact results.
foreach(t alignment cell_estimate distributions joint_fit score_test
    trace_mechanisms diagnosis)
  beltsim_test(diagnosis_${t}_test SOURCES ${t}_test.cc LIBS beltsim_diagnosis)
endforeach()
