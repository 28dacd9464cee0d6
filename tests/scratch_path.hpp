#pragma once
// Test support: a path under the system's temp directory for a test's files, unique to the
// test binary as well as to `name`. ctest -j runs the plain and the sanitizer build of the same
// test (`asan.` prefix) at once, and a shared path let one delete or overwrite what the
// other was about to read. The binary's name keeps the paths stable from run to run, so a
// rerun replaces its own leftovers instead of piling up new ones.
#include <errno.h>  // program_invocation_short_name (glibc)

#include <filesystem>
#include <string>

namespace tlsph::testing {

inline std::filesystem::path scratchPath(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("tlsph_" + std::string(program_invocation_short_name) + "_" + name);
}

}  // namespace tlsph::testing
