# Tests of siftvs_live: a dry run on a recorded approach (the twist's direction and size), its command-line
# errors, its window under Xvfb (a screenshot with the matches marked, the window's loss), and closed loops
# on ViSP's simulators.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
foreach(t test_live_sequence test_live_display test_live_simulate)
  # the display tests one at a time: two `xvfb-run -a` started together may pick the same display
  set(properties LABELS live)
  if(t STREQUAL "test_live_display")
    list(APPEND properties RESOURCE_LOCK xvfb)
  endif()
  siftvs_add_gtest(${t} SOURCES ${t}.cpp LIBS siftvs_perception_testing opencv_imgcodecs opencv_imgproc opencv_videoio
    PROPERTIES ${properties})
  target_compile_definitions(${t} PRIVATE SIFTVS_LIVE_PROGRAM="$<TARGET_FILE:siftvs_live>")
  add_dependencies(${t} siftvs_live)
endforeach()
