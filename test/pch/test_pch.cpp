// The translation unit that builds the tests' precompiled header (test/CMakeLists.txt); nothing else.
