# Tests of siftvs::sim: one executable per source file of src/sim (the internal headers through siftvs_sim_internal).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d)

# Under the Debug preset's AddressSanitizer, ignore Mesa's own per-context leaks (see lsan.supp).
set(_sim_env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")

set(_sim_tests
  error_handler
  model
  texture
  camera_model
  pose_displacement
  renderer
  free_camera
  katana_arm
  katana_robot
  tabletop_scene
)
foreach(_name IN LISTS _sim_tests)
  siftvs_add_gtest(test_sim_${_name}
    SOURCES test_${_name}.cpp
    LIBS siftvs_sim_internal opencv_imgproc opencv_imgcodecs opencv_features2d visp_robot
    PROPERTIES LABELS sim TIMEOUT 120 ENVIRONMENT "${_sim_env}")
endforeach()

# The command-line renderer: good arguments write a non-blank image, bad ones fail with usage.
if(TARGET siftvs_render)
set(_render $<TARGET_FILE:siftvs_render>)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${_out})
add_test(NAME sim_render_cli_katana
  COMMAND ${CMAKE_COMMAND} -DRENDER=${_render} -DOUT=${_out}/katana.png -DDEPTH=${_out}/katana_depth.png
          "-DARGS=--scene;katana;--width;320;--height;240;--pose;5 -5 -20 2 -3 10"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render_cli.cmake)
add_test(NAME sim_render_cli_free
  COMMAND ${CMAKE_COMMAND} -DRENDER=${_render} -DOUT=${_out}/free.png -DDEPTH=${_out}/free_depth.npy
          "-DARGS=--scene;free;--width;160;--height;120;--quality;--texture;${PROJECT_SOURCE_DIR}/models/assets/target_texture.png"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render_cli.cmake)
# name|usage error?|arguments separated by commas
set(_bad_args
  "no_arguments|ON|"
  "missing_out|ON|--scene,katana"
  "bad_width|ON|--scene,katana,--width,0,--out,${_out}/x.png"
  "bad_pose|ON|--scene,katana,--pose,1 2 3,--out,${_out}/x.png"
  "unknown_option|ON|--scene,katana,--out,${_out}/x.png,--fast"
  "bad_scene_file|OFF|--scene,${_out}/nowhere.xml,--out,${_out}/x.png"
  "bad_texture|OFF|--scene,katana,--texture,${_out}/missing.jpg,--out,${_out}/x.png"
  "bad_depth_format|OFF|--scene,free,--out,${_out}/x.png,--depth,${_out}/x.bmp")
foreach(_case IN LISTS _bad_args)
  string(REPLACE "|" ";" _parts "${_case}")
  list(POP_FRONT _parts _case_name _usage)
  string(REPLACE "," "\\;" _parts "${_parts}")
  string(REPLACE "${_out}/" "${_out}/${_case_name}_" _parts "${_parts}")
  add_test(NAME sim_render_cli_rejects_${_case_name}
    COMMAND ${CMAKE_COMMAND} -DRENDER=${_render} "-DARGS=${_parts}" -DEXPECT_USAGE=${_usage}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render_cli_rejects.cmake)
  set_tests_properties(sim_render_cli_rejects_${_case_name} PROPERTIES LABELS sim TIMEOUT 60
    ENVIRONMENT "${_sim_env}")
endforeach()
# llvmpipe's thread count (siftvs_benchmark sets LP_NUM_THREADS=0 with several workers) changes no pixel
add_test(NAME sim_render_threads_identical
  COMMAND ${CMAKE_COMMAND} -DRENDER=${_render} -DOUT=${_out}
          "-DARGS=--scene;free;--width;640;--height;480;--pose;10 -5 20 3 -2 15"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render_threads.cmake)
set_tests_properties(sim_render_cli_katana sim_render_cli_free sim_render_threads_identical PROPERTIES LABELS sim
  TIMEOUT 60 ENVIRONMENT "${_sim_env}")
endif()

# The committed default texture must be exactly what scripts/make_texture.py generates. Needs a
# Python 3 with numpy (Debian's /usr/bin/python3 has it); skipped where there is none.
find_program(SIFTVS_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SIFTVS_SYSTEM_PYTHON3)
  find_program(SIFTVS_SYSTEM_PYTHON3 NAMES python3)
endif()
if(SIFTVS_SYSTEM_PYTHON3)
  execute_process(COMMAND ${SIFTVS_SYSTEM_PYTHON3} -c "import numpy"
    RESULT_VARIABLE _numpy_missing OUTPUT_QUIET ERROR_QUIET)
  if(_numpy_missing EQUAL 0)
    add_test(NAME sim_texture_is_reproducible
      COMMAND ${SIFTVS_SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/make_texture.py --check
              ${PROJECT_SOURCE_DIR}/models/assets/target_texture.png)
    set_tests_properties(sim_texture_is_reproducible PROPERTIES LABELS sim TIMEOUT 60)
    # and the tabletop's object textures what scripts/make_object_textures.py generates
    add_test(NAME sim_object_textures_are_reproducible
      COMMAND ${SIFTVS_SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/make_object_textures.py --check
              ${PROJECT_SOURCE_DIR}/models/assets/tabletop)
    set_tests_properties(sim_object_textures_are_reproducible PROPERTIES LABELS sim TIMEOUT 60)
  else()
    message(STATUS "siftvs: ${SIFTVS_SYSTEM_PYTHON3} has no numpy; sim_texture_is_reproducible not added")
  endif()
endif()
