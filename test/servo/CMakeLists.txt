# Under the Debug preset's AddressSanitizer, ignore Mesa's own per-context leaks (test/sim/lsan.supp).
set(_servo_env "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/test/sim/lsan.supp")
siftvs_add_gtest(test_servo_run SOURCES test_servo_run.cpp LIBS siftvs_servo_core
  PROPERTIES LABELS closed_loop ENVIRONMENT "${_servo_env}")

# the command line: wrong arguments exit 2 with usage, a blank target exits 1 with a message
set(servo $<TARGET_FILE:siftvs_servo>)
# each test writes into its own directory: @OUT@ in its arguments becomes cli_out/<name>
set(out @OUT@)
function(servo_cli_test name code regex)
  string(REPLACE "@OUT@" "${CMAKE_CURRENT_BINARY_DIR}/cli_out/${name}" command "${ARGN}")
  add_test(NAME servo_cli.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" -DEXPECTED_CODE=${code} "-DREGEX=${regex}"
            -DCLEAN=${CMAKE_CURRENT_BINARY_DIR}/cli_out/${name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
  set_tests_properties(servo_cli.${name} PROPERTIES ENVIRONMENT "${_servo_env}")
endfunction()
servo_cli_test(no_arguments 2 "required" ${servo})
servo_cli_test(bad_dof 2 "dof" ${servo} --scene free --dof 5 --scheme decoupled --initial "0 0 0 0 0 0" --out ${out})
servo_cli_test(bad_initial 2 "6 numbers" ${servo} --scene free --dof 4 --scheme decoupled --initial "1 2 3" --out ${out})
servo_cli_test(bad_scheme 2 "scheme" ${servo} --scene free --dof 4 --scheme hybrid --initial "0 0 0 0 0 0" --out ${out})
servo_cli_test(missing_texture 2 "texture" ${servo} --scene free --dof 4 --scheme decoupled --initial "0 0 0 0 0 0"
  --texture /nonexistent.png --out ${out})
servo_cli_test(one_to_one_baseline 2 "one-to-one" ${servo} --scene free --dof 4 --scheme points --controller one-to-one
  --initial "0 0 0 0 0 0" --out ${out} --no-plots)
servo_cli_test(missing_scene 1 "scene.xml|No such|cannot" ${servo} --scene /nonexistent/scene.xml --dof 4
  --scheme decoupled --initial "0 0 0 0 0 0" --out ${out} --no-plots)
servo_cli_test(katana_six_dof 2 "the Katana 6M180 has 5 joints: 6DOF servoing needs the free camera" ${servo} --scene katana --dof 6 --scheme decoupled --initial "0 0 0 0 0 0"
  --out ${out} --no-plots)
servo_cli_test(blank_target 1 "keypoints" ${servo} --scene free --dof 4 --scheme decoupled --initial "10 0 0 0 0 0"
  --texture ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/blank_texture.png --width 320 --height 240 --out ${out} --no-plots)
servo_cli_test(feature_gains_baseline 2 "feature gains" ${servo} --scene free --dof 4 --scheme points
  --feature-gains "1 1 1 1" --initial "0 0 0 0 0 0" --out ${out} --no-plots)
servo_cli_test(feature_gains_count 2 "one gain per feature row" ${servo} --scene free --dof 4 --scheme decoupled
  --feature-gains "1 1" --initial "0 0 0 0 0 0" --width 160 --height 120 --out ${out} --no-plots)
servo_cli_test(bad_depth_feature 2 "depth-feature" ${servo} --scene free --dof 4 --scheme decoupled
  --depth-feature area --initial "0 0 0 0 0 0" --out ${out} --no-plots)
servo_cli_test(depth_feature_baseline 2 "depth feature" ${servo} --scene free --dof 4 --scheme points
  --depth-feature scale --initial "0 0 0 0 0 0" --out ${out} --no-plots)
# the photometric baseline servoes on the rendered image (no SIFT) from a small displacement
servo_cli_test(photometric_poster 0 "settled after [0-9]+ iterations, converged" ${servo} --scene poster --dof 6
  --method photometric --initial "10 -10 20 1 -1 3" --out ${out} --no-plots)
# a sparse scene (one small package, 6 % of the image): from a start 514 mm and 91 deg off, the default
# perception detects the sparse reference at full resolution and converges; the downscale fixed at 0.6
# (the behaviour before SiftOptions::sparseKeypoints) stops at the first image with too few matches
servo_cli_test(sparse_scene_converges 0 "settled after [0-9]+ iterations, converged" ${servo} --scene sparse --dof 6
  --method decoupled:full --initial "-436.76 -258.91 78.92 -33.64 47.85 90.25" --out ${out} --no-plots)
servo_cli_test(sparse_scene_fixed_downscale 1 "too few matches after 0 iterations" ${servo} --scene sparse --dof 6
  --method decoupled:full --initial "-436.76 -258.91 78.92 -33.64 47.85 90.25" --sparse-keypoints 0 --out ${out}
  --no-plots)
