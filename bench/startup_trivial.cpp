// Baseline of bench/startup_bench.sh: the cheapest C++ program that still loads libstdc++ and
// writes a line through iostream, so a command's start-up can be quoted as a ratio to it.
#include <iostream>

int main() {
  std::cout << "trivial\n";
  return 0;
}
