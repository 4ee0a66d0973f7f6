# Tests of siftvs_benchmark: statistics, starts, rows, aggregation, and a tiny benchmark end to end
# (3 starts, 2 methods, ideal keypoints): jobs, shards + merge, resume.
set(_benchmark_env "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/test/sim/lsan.supp")
siftvs_add_gtest(test_benchmark_statistics SOURCES test_statistics.cpp LIBS siftvs_benchmark_core)
siftvs_add_gtest(test_benchmark_starts SOURCES test_start_generator.cpp LIBS siftvs_benchmark_core)
siftvs_add_gtest(test_benchmark_rows SOURCES test_run_row.cpp test_aggregate.cpp LIBS siftvs_benchmark_core)
siftvs_add_gtest(test_benchmark_end_to_end SOURCES test_end_to_end.cpp LIBS siftvs_benchmark_core
  PROPERTIES LABELS closed_loop TIMEOUT 600 ENVIRONMENT "${_benchmark_env}")
set(_bench $<TARGET_FILE:siftvs_benchmark>)
set(_expect ${PROJECT_SOURCE_DIR}/test/servo/expect_exit.cmake)
add_test(NAME benchmark_cli.tiny
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_bench};--scene;free;--dof;6;--starts;3;--methods;decoupled:full,points;--observer;ideal;--width;160;--height;120;--no-figures;--out;${CMAKE_CURRENT_BINARY_DIR}/cli_tiny"
          -DEXPECTED_CODE=0 "-DREGEX=decoupled:full.*points" -DCLEAN=${CMAKE_CURRENT_BINARY_DIR}/cli_tiny -P ${_expect})
add_test(NAME benchmark_cli.bad_tilt_in_4dof
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_bench};--scene;katana;--dof;4;--tilt-deg;10;--out;${CMAKE_CURRENT_BINARY_DIR}/cli_bad_tilt"
          -DEXPECTED_CODE=2 "-DREGEX=tilt" -P ${_expect})
add_test(NAME benchmark_cli.katana_six_dof
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_bench};--scene;katana;--dof;6;--starts;2;--methods;decoupled:full;--out;${CMAKE_CURRENT_BINARY_DIR}/cli_katana6"
          -DEXPECTED_CODE=2 "-DREGEX=the Katana 6M180 has 5 joints: 6DOF servoing needs the free camera"
          -DCLEAN=${CMAKE_CURRENT_BINARY_DIR}/cli_katana6 -DABSENT=${CMAKE_CURRENT_BINARY_DIR}/cli_katana6 -P ${_expect})
add_test(NAME benchmark_cli.look_at_in_4dof
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_bench};--scene;poster;--dof;4;--tilt-deg;0;--sampler;look-at;--out;${CMAKE_CURRENT_BINARY_DIR}/cli_look_at4"
          -DEXPECTED_CODE=2 "-DREGEX=look-at.*--dof 6" -P ${_expect})
add_test(NAME benchmark_cli.bad_method
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_bench};--scene;free;--dof;6;--methods;decoupled:full,hybrid;--out;${CMAKE_CURRENT_BINARY_DIR}/cli_bad_method"
          -DEXPECTED_CODE=2 "-DREGEX=unknown method" -P ${_expect})
add_test(NAME benchmark_cli.bad_shard
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_bench};--scene;free;--dof;6;--shard;3/2;--out;${CMAKE_CURRENT_BINARY_DIR}/cli_bad_shard"
          -DEXPECTED_CODE=2 "-DREGEX=shard" -P ${_expect})
add_test(NAME benchmark_cli.merge_missing
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_bench};merge;${CMAKE_CURRENT_BINARY_DIR};--out;${CMAKE_CURRENT_BINARY_DIR}/cli_merge"
          -DEXPECTED_CODE=1 "-DREGEX=protocol.json" -P ${_expect})
# the hemisphere's and the memory's flags, refused before anything is written (no --out made)
function(siftvs_benchmark_refused name regex)
  string(JOIN ";" _args ${ARGN})
  add_test(NAME benchmark_cli.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_bench};--scene;poster;--dof;6;${_args};--out;${CMAKE_CURRENT_BINARY_DIR}/cli_${name}"
            -DEXPECTED_CODE=2 "-DREGEX=${regex}" -DCLEAN=${CMAKE_CURRENT_BINARY_DIR}/cli_${name}
            -DABSENT=${CMAKE_CURRENT_BINARY_DIR}/cli_${name} -P ${_expect})
  set_tests_properties(benchmark_cli.${name} PROPERTIES ENVIRONMENT "${_benchmark_env}")
endfunction()
siftvs_benchmark_refused(bad_off_axis "off-axis-deg must be A:B" --sampler hemisphere --off-axis-deg 50-80)
siftvs_benchmark_refused(off_axis_90 "A <= B < 90" --sampler hemisphere --off-axis-deg 50:95)
siftvs_benchmark_refused(bad_distance "0 < D1 <= D2" --sampler hemisphere --distance-m 0:0.8)
siftvs_benchmark_refused(bad_rings "neither rings" --key-views ring:20:8)
siftvs_benchmark_refused(bad_ring_angle "not an angle" --key-views rings:20,95:8)
siftvs_benchmark_refused(missing_memory "neither rings" --key-views ${CMAKE_CURRENT_BINARY_DIR}/no_such_memory)
siftvs_benchmark_refused(memory_with_ideal "needs the rendered observer" --key-views rings:30:4 --observer ideal)
siftvs_benchmark_refused(bad_blend "hand-over-blend" --key-views rings:30:4 --hand-over-blend -1)
siftvs_benchmark_refused(photometric_ideal "photometric servoes on the rendered image" --methods photometric
  --observer ideal)
siftvs_benchmark_refused(photometric_memory "photometric servoes on the rendered image" --methods photometric
  --key-views rings:30:4)
set_tests_properties(benchmark_cli.tiny benchmark_cli.bad_tilt_in_4dof benchmark_cli.katana_six_dof
  benchmark_cli.look_at_in_4dof benchmark_cli.bad_method benchmark_cli.bad_shard
  benchmark_cli.merge_missing PROPERTIES ENVIRONMENT "${_benchmark_env}")
