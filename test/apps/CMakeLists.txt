# The programs' shared command line (apps/common): every enum flag takes exactly the names the logs write;
# every program refuses a bad command line in one line.
siftvs_add_gtest(test_command_line SOURCES test_command_line.cpp LIBS siftvs_app_common)

# Every program refuses a bad command line the same way: exit status 2, one line on stderr saying what is
# wrong and what is accepted, nothing on stdout (no help dump, nothing moved or written).
set(_refused ${PROJECT_SOURCE_DIR}/examples/check_refused.cmake)
function(siftvs_program_refuses name program expect)
  add_test(NAME program_refuses.${name}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}> "-DARGS=${ARGN}" "-DEXPECT=${expect}" -P ${_refused})
endfunction()
siftvs_program_refuses(benchmark_starts siftvs_benchmark "--starts must be at least 1, got 0"
  --scene free --dof 6 --starts 0)
siftvs_program_refuses(benchmark_geometry siftvs_benchmark "--geometry must be fundamental, homography or none"
  --scene free --dof 6 --geometry affine)
siftvs_program_refuses(benchmark_unknown siftvs_benchmark "not expected: --bogus" --scene free --dof 6 --out x --bogus)
siftvs_program_refuses(benchmark_merge siftvs_benchmark "^siftvs_benchmark merge: directories is required" merge)
siftvs_program_refuses(servo_dof siftvs_servo "--dof must be 4 or 6, got '5'"
  --scene free --dof 5 --method decoupled:full --initial "0 0 0 0 0 0")
siftvs_program_refuses(servo_unknown siftvs_servo "not expected: --bogus"
  --scene free --dof 6 --method decoupled:full --initial "0 0 0 0 0 0" --out x --bogus)
siftvs_program_refuses(servo_final_stage siftvs_servo "--final-stage must be none or points, got 'ibvs'"
  --scene free --dof 6 --method decoupled:full --initial "0 0 0 0 0 0" --final-stage ibvs)
siftvs_program_refuses(servo_final_stage_error siftvs_servo "--final-stage-error must be above 0, got 0"
  --scene free --dof 6 --method decoupled:full --initial "0 0 0 0 0 0" --final-stage-error 0)
siftvs_program_refuses(live_final_stage siftvs_live "--final-stage must be none or points, got 'ibvs'"
  --video a%03d.png --final-stage ibvs)
siftvs_program_refuses(live_downscale siftvs_live "--downscale must be between 0.05 and 1, got 3"
  --video a%03d.png --downscale 3)
siftvs_program_refuses(live_unknown siftvs_live "not expected: --bogus" --video a%03d.png --bogus)
siftvs_program_refuses(render_width siftvs_render "--width must be between 1 and 8192, got 0"
  --scene free --out x.png --width 0)
siftvs_program_refuses(render_unknown siftvs_render "not expected: --bogus" --scene free --out x.png --bogus)
siftvs_program_refuses(figure2_step siftvs_figure2 "--step must be above 0, got -1" --out x.csv --step -1)
siftvs_program_refuses(figure2_unknown siftvs_figure2 "not expected: --bogus" --out x.csv --bogus)
# --help is an answer: status 0, the options on stdout
add_test(NAME program_help.benchmark COMMAND siftvs_benchmark --help)
set_tests_properties(program_help.benchmark PROPERTIES PASS_REGULAR_EXPRESSION "--starts")
