# The Python module's tests: pytest, one ctest per file, on the module in the build tree; the C++ calls
# they compare with bit for bit (reference_match); the Python examples run as a user runs them.
add_executable(python_reference_match reference_match.cpp)
target_link_libraries(python_reference_match PRIVATE siftvs::perception siftvs::control opencv_imgcodecs)
siftvs_set_warnings(python_reference_match)

set(_python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "SIFTVS_REFERENCE_MATCH=$<TARGET_FILE:python_reference_match>" "SIFTVS_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
foreach(file test_matching test_loop test_errors test_sim)
  add_test(NAME python.${file}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file}.py)
  set_tests_properties(python.${file} PROPERTIES ENVIRONMENT "${_python_env}" LABELS python)
endforeach()
foreach(example servo_poster python_camera_and_arm)
  add_test(NAME example.python.${example}
    COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/${example}.py)
  set_tests_properties(example.python.${example} PROPERTIES ENVIRONMENT "${_python_env}" LABELS python
    PASS_REGULAR_EXPRESSION "settled after [0-9]+ iterations, 0\\.[0-4][0-9]* mm from the goal")
endforeach()
