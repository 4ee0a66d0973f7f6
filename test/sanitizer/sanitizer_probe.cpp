// A program with one deliberate fault, chosen by its argument, for the tests that check a sanitizer
// report fails a test in the `debug` preset (UBSan's default is to print and carry on, and ctest
// shows nothing of a test that passes).
#include <climits>
#include <cstdio>
#include <cstring>
#include <memory>

int main(int argc, char **argv)
{
  if (argc != 2) {
    std::fprintf(stderr, "usage: sanitizer_probe ubsan|asan\n");
    return 2;
  }
  volatile int offset = argc; // unknown to the optimiser
  if (std::strcmp(argv[1], "ubsan") == 0) {
    int big = INT_MAX - 1;
    big += offset; // signed overflow: undefined behaviour
    std::printf("%d\n", big);
  }
  else if (std::strcmp(argv[1], "asan") == 0) {
    auto buffer = std::make_unique<int[]>(4);
    buffer[2 + offset] = 1; // one past the end: heap-buffer-overflow
    std::printf("%d\n", buffer[0]);
  }
  return 0;
}
