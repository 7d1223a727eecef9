# libFuzzer targets of the recordings parsers, built with clang++ whatever the
# project's compiler is (scripts/fuzz_recordings.sh runs them).  The parsers
# are std-only, so their sources compile here without the rest of beltsim.
option(BELTSIM_FUZZ "Build the libFuzzer targets of the recordings parsers (needs clang++)" OFF)
if(NOT BELTSIM_FUZZ)
  return()
endif()
find_program(BELTSIM_CLANGXX clang++)
if(NOT BELTSIM_CLANGXX)
  message(WARNING "BELTSIM_FUZZ=ON but no clang++: the recordings fuzzers are not built")
  return()
endif()

set(common text units pad_names recording_error)
add_custom_target(recordings_fuzzers)
foreach(pair tekscan:tekscan_reader csv:csv_recording_reader)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 parser)
  list(GET pair 1 reader)
  set(sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${parser}.cc)
  foreach(source ${reader} ${common})
    list(APPEND sources ${PROJECT_SOURCE_DIR}/recordings/${source}.cc)
  endforeach()
  add_custom_command(OUTPUT fuzz_${parser}
    COMMAND ${BELTSIM_CLANGXX} -std=c++20 -O1 -g -fno-omit-frame-pointer
      -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
      -I${PROJECT_SOURCE_DIR} ${sources} -o fuzz_${parser}
    DEPENDS ${sources}
    COMMENT "libFuzzer target fuzz_${parser}")
  add_custom_target(fuzz_${parser}_build DEPENDS fuzz_${parser})
  add_dependencies(recordings_fuzzers fuzz_${parser}_build)
endforeach()
