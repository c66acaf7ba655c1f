// SPDX-License-Identifier: MIT
// A main() for the fuzz target without libFuzzer (any compiler; CTest runs it on the corpus):
//   fuzz_replay FILE_OR_DIR... [--mutations N]
// runs LLVMFuzzerTestOneInput on every file, then, with --mutations, on N deterministic
// mutations of each (byte flips, insertions, deletions and copies, from a fixed seed), so that
// the same run finds the same thing on every machine. libFuzzer's coverage-guided search is
// scripts/fuzz.sh.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

using bytes = std::vector<std::uint8_t>;

bytes read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return bytes(std::istreambuf_iterator<char>(in), {});
}

// xorshift64*: small, fast and the same everywhere.
struct generator {
  std::uint64_t state;
  std::uint64_t next() {
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return state * 2685821657736338717ull;
  }
  std::size_t below(std::size_t n) { return n ? static_cast<std::size_t>(next() % n) : 0; }
};

void mutate(bytes& b, generator& g) {
  switch (g.below(4)) {
    case 0:  // flip a bit
      if (!b.empty()) b[g.below(b.size())] ^= static_cast<std::uint8_t>(1u << g.below(8));
      break;
    case 1:  // insert a byte
      b.insert(b.begin() + static_cast<long>(g.below(b.size() + 1)),
               static_cast<std::uint8_t>(g.next()));
      break;
    case 2:  // delete a byte
      if (!b.empty()) b.erase(b.begin() + static_cast<long>(g.below(b.size())));
      break;
    default:  // overwrite a byte with one from elsewhere
      if (!b.empty()) b[g.below(b.size())] = b[g.below(b.size())];
      break;
  }
}

void run(const bytes& b) { LLVMFuzzerTestOneInput(b.data(), b.size()); }

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> files;
  std::size_t mutations = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--mutations" && i + 1 < argc) {
      mutations = std::strtoull(argv[++i], nullptr, 10);
    } else if (std::filesystem::is_directory(arg)) {
      for (const auto& entry : std::filesystem::directory_iterator(arg)) {
        if (entry.is_regular_file()) files.push_back(entry.path());
      }
    } else {
      files.emplace_back(arg);
    }
  }
  std::sort(files.begin(), files.end());  // the same order everywhere
  std::size_t runs = 0;
  for (std::size_t f = 0; f < files.size(); ++f) {
    const bytes original = read_file(files[f]);
    run(original);
    ++runs;
    generator g{0x9e3779b97f4a7c15ull ^ (f + 1)};
    for (std::size_t m = 0; m < mutations; ++m) {
      bytes b = original;
      for (std::size_t k = 1 + g.below(4); k > 0; --k) mutate(b, g);
      run(b);
      ++runs;
    }
  }
  std::printf("fuzz_replay: %zu inputs from %zu files, no invariant broken\n", runs, files.size());
  return files.empty() ? 1 : 0;
}
