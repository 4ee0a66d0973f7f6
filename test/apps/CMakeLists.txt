# The programs' shared command line (apps/common): every enum flag takes exactly the names the logs write.
siftvs_add_gtest(test_command_line SOURCES test_command_line.cpp LIBS siftvs_app_common)
