# Fails when a C++ file of the tree differs from the house style of .clang-format.
# cmake -DCLANG_FORMAT=... -DSOURCE_DIR=... -P check_format.cmake
file(GLOB_RECURSE files LIST_DIRECTORIES false
  "${SOURCE_DIR}/include/*.h" "${SOURCE_DIR}/src/*.h" "${SOURCE_DIR}/src/*.cpp"
  "${SOURCE_DIR}/apps/*.h" "${SOURCE_DIR}/apps/*.cpp" "${SOURCE_DIR}/test/*.h" "${SOURCE_DIR}/test/*.cpp"
  "${SOURCE_DIR}/examples/*.h" "${SOURCE_DIR}/examples/*.cpp" "${SOURCE_DIR}/python/*.h" "${SOURCE_DIR}/python/*.cpp")
execute_process(COMMAND ${CLANG_FORMAT} --dry-run -Werror --style=file ${files}
  WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "files not in the house style (clang-format-16 -i FILE fixes them):\n${err}")
endif()
list(LENGTH files count)
message(STATUS "${count} files in the house style")
