// libFuzzer target: the CSV particle-file reader. Any bytes must give particles or an
// InputError naming the file and line, never a crash.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "framework/errors.hpp"
#include "framework/geometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/tlsph_fuzz_particles_" + std::to_string(getpid()) + ".csv";
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    tlsph::readParticleFile(path, 1e-9);
  } catch (const tlsph::InputError&) {
  }
  return 0;
}
