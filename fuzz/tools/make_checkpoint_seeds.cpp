// SPDX-License-Identifier: MIT
// Writes the seed corpus of fuzz_checkpoint (fuzz/corpus/checkpoint/): valid checkpoints of
// the fuzz target's small wall, at rest and after 1500 steps (springs broken), each in both
// input modes (first byte 0: as is; 1: length and checksum recomputed by the target).
// Rebuild the seeds whenever the checkpoint format or the wall changes:
//     c++ -std=c++20 -Iinclude -Ifuzz -I/usr/include/eigen3 -o /tmp/seeds
//         fuzz/tools/make_checkpoint_seeds.cpp && /tmp/seeds fuzz/corpus/checkpoint
// (one command, written on two lines)
#include "checkpoint_wall.hpp"

#include <edem/io/checkpoint.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_checkpoint_seeds DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  edem::specimens::shear_wall w(edem_fuzz::checkpoint_wall_params());
  edem_fuzz::add_checkpoint_contact(w.model());
  auto write = [&](const char* name, const std::string& bytes) {
    for (const char mode : {'\0', '\1'}) {
      std::ofstream out(dir / (std::string(name) + (mode ? "_fixup" : "_raw")), std::ios::binary);
      out.put(mode);
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
  };
  write("rest", edem::io::checkpoint_bytes(w.model()));
  w.run({}, {}, 1500);
  std::printf("after 1500 steps: %zu springs broken, %zu listed contact pairs, %zu touching\n",
              w.model().broken_count(), w.model().contacts().pairs().size(),
              w.model().contacts().touching_pairs());
  write("run1500", edem::io::checkpoint_bytes(w.model(), "user blob"));
  return 0;
}
