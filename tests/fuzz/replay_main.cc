// Runs a fuzz harness without libFuzzer: on every file of the corpus paths given, then on
// `--mutations N` mutations of each (byte flips, LCM's dangerous integers written over a
// length, cuts and insertions), from a fixed seed, so that a failure is the same on every run.
// `--keep FILE` writes each input there before it runs: after a crash, FILE is the input.
//   fuzz_wire --mutations 1000 [--keep FILE] DIR|FILE...
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_harness.h"

namespace {

struct Random {
  std::uint64_t state = 0x9e3779b97f4a7c15ULL;
  std::uint64_t next() {  // xorshift64*
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return state * 2685821657736338717ULL;
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

std::vector<std::uint8_t> mutated(std::vector<std::uint8_t> bytes, Random& random) {
  static const std::uint32_t kIntegers[] = {0, 1, 0xffffffffu, 0x80000000u, 0x7fffffffu, 0x20000000u, 0x40000000u};
  const int edits = 1 + static_cast<int>(random.below(4));
  for (int e = 0; e < edits; ++e) {
    switch (random.below(5)) {
      case 0:  // a byte flipped
        if (!bytes.empty()) bytes[random.below(bytes.size())] ^= static_cast<std::uint8_t>(1u << random.below(8));
        break;
      case 1:  // a byte replaced
        if (!bytes.empty()) bytes[random.below(bytes.size())] = static_cast<std::uint8_t>(random.next());
        break;
      case 2:  // a big-endian int32 written over: LCM lengths and counts
        if (bytes.size() >= 4) {
          const std::size_t at = random.below(bytes.size() - 3);
          const std::uint32_t v = kIntegers[random.below(std::size(kIntegers))];
          for (int i = 0; i < 4; ++i) bytes[at + i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
        }
        break;
      case 3:  // cut short
        bytes.resize(random.below(bytes.size() + 1));
        break;
      case 4:  // bytes inserted
        bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(random.below(bytes.size() + 1)), 1 + random.below(8),
                     static_cast<std::uint8_t>(random.next()));
        break;
    }
  }
  return bytes;
}

std::vector<std::uint8_t> read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::uint8_t> bytes;
  char c;
  while (in.get(c)) bytes.push_back(static_cast<std::uint8_t>(c));
  return bytes;
}

}  // namespace

int main(int argc, char** argv) {
  long mutations = 100;
  std::string keep;
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--mutations" && i + 1 < argc) {
      mutations = std::strtol(argv[++i], nullptr, 10);
    } else if (arg == "--keep" && i + 1 < argc) {
      keep = argv[++i];
    } else if (std::filesystem::is_directory(arg)) {
      for (const auto& entry : std::filesystem::recursive_directory_iterator(arg))
        if (entry.is_regular_file()) files.push_back(entry.path());
    } else if (std::filesystem::is_regular_file(arg)) {
      files.emplace_back(arg);
    } else {
      std::cerr << argv[0] << ": no such corpus file or folder: " << arg << "\n";
      return 2;
    }
  }
  if (files.empty()) {
    std::cerr << argv[0] << ": the corpus is empty\n";
    return 2;
  }
  std::sort(files.begin(), files.end());  // the same order, so the same mutations, every run
  Random random;
  long runs = 0;
  const auto run = [&](const std::vector<std::uint8_t>& input) {
    if (!keep.empty())
      std::ofstream(keep, std::ios::binary)
          .write(reinterpret_cast<const char*>(input.data()), static_cast<std::streamsize>(input.size()));
    LLVMFuzzerTestOneInput(input.data(), input.size());
    ++runs;
  };
  for (const auto& file : files) {
    const std::vector<std::uint8_t> seed = read(file);
    run(seed);
    for (long m = 0; m < mutations; ++m) run(mutated(seed, random));
  }
  std::cout << argv[0] << ": " << runs << " inputs from " << files.size() << " seeds, no crash\n";
  return 0;
}
