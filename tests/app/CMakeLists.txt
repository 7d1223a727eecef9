# Runs build/beltsim as a user would.
add_library(beltsim_run_process STATIC run_beltsim.cc)
target_include_directories(beltsim_run_process PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(beltsim_run_process PUBLIC nlohmann_json::nlohmann_json)
target_compile_definitions(beltsim_run_process PRIVATE BELTSIM_BINARY="$<TARGET_FILE:beltsim>")

beltsim_test(cli_test SOURCES cli_test.cc LIBS beltsim_run_process)
beltsim_test(calibrate_cli_test SOURCES calibrate_cli_test.cc LIBS beltsim_run_process)
add_dependencies(cli_test beltsim)
add_dependencies(calibrate_cli_test beltsim)
beltsim_test(rig_outputs_test SOURCES rig_outputs_test.cc LIBS beltsim_run_process beltsim_output)
add_dependencies(rig_outputs_test beltsim)
beltsim_test(shear_cli_test SOURCES shear_cli_test.cc LIBS beltsim_run_process)
add_dependencies(shear_cli_test beltsim)
beltsim_test(diagnose_cli_test SOURCES diagnose_cli_test.cc LIBS beltsim_run_process)
add_dependencies(diagnose_cli_test beltsim)
# The diagnosis on 1, 2 and 3 ranks against its serial run (tests/CMakeLists.txt,
# beltsim_ranks_test).
beltsim_ranks_test(diagnose_ranks_test SOURCE diagnose_ranks_test.cc TEST diagnose_ranks)
# The diagnosis's run cache, serially and on 2 ranks.
beltsim_ranks_test(diagnose_cache_test SOURCE diagnose_cache_test.cc TEST diagnose_cache)
