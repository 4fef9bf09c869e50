// SPDX-License-Identifier: MIT
#include <edem/edem.hpp>

#include <cstdio>

int main() {
  std::printf("edem %d.%d.%d\n", edem::version_major, edem::version_minor, edem::version_patch);
  return 0;
}
