# Unit tests of the rig's geometry, kinematics and analysis.
set(rig_tests rig_geometry side_motion phase_average spectrum profile_summary)
foreach(t ${rig_tests})
  string(REGEX REPLACE "^rig_" "" short ${t})
  beltsim_test(rig_${short}_test SOURCES ${t}_test.cc LIBS beltsim_rig)
endforeach()

