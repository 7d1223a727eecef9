beltsim_test(cli_test SOURCES cli_test.cc run_beltsim.cc LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_test beltsim)
