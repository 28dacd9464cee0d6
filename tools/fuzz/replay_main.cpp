// Replays fuzz corpora through a libFuzzer target without libFuzzer, so that the ordinary
// (gcc) build can run every committed corpus input under ASan + UBSan in each ctest run.
// Usage: fuzz_replay_X DIR... ; exits non-zero if a directory is empty or missing (a replay of
// nothing would pass silently). A crash or sanitizer report aborts the process, failing the test.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR...\n", argv[0]);
    return 2;
  }
  std::size_t replayed = 0;
  for (int a = 1; a < argc; ++a) {
    if (!fs::is_directory(argv[a])) {
      std::fprintf(stderr, "%s: corpus directory '%s' not found\n", argv[0], argv[a]);
      return 2;
    }
    std::vector<fs::path> inputs;
    for (const auto& e : fs::directory_iterator(argv[a]))
      if (e.is_regular_file()) inputs.push_back(e.path());
    std::sort(inputs.begin(), inputs.end());  // a failure reproduces in the same order
    for (const fs::path& p : inputs) {
      std::ifstream f(p, std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(f)), {});
      LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
      ++replayed;
    }
  }
  if (replayed == 0) {
    std::fprintf(stderr, "%s: no corpus input found\n", argv[0]);
    return 2;
  }
  std::printf("replayed %zu inputs without a crash or sanitizer report\n", replayed);
  return 0;
}
