// Writes the generated language reference to the path given (dsl/REFERENCE.md).
#include <cstdio>
#include <fstream>

#include "dsl/dsl_reference.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: dsl_reference OUTPUT.md\n");
    return 2;
  }
  std::ofstream out(argv[1], std::ios::binary);
  out << hudsim::dsl::generate_reference();
  return out ? 0 : 1;
}
