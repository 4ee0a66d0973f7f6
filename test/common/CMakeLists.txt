# Tests of src/common, the internal helpers every library shares.
siftvs_add_gtest(test_numeric SOURCES test_numeric.cpp LIBS siftvs_common_internal)
