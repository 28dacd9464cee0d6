#pragma once
// Error types. Each carries a message that says where, what was found and what was expected;
// the command line prints it as it is and exits with the type's own exit code.
#include <stdexcept>
#include <string>

namespace tlsph {

// Bad user input (case file, particle file, command line). Thrown before anything runs.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A field, module or exchange asked for something the scene does not provide.
class SetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The run became unstable or unphysical: the message names step, particle and quantity.
class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output file could not be written (no space left, a file-size limit, permissions): the
// message names the file and the reason. The files already on disk are the last good ones
// (every writer replaces its file atomically).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The run was stopped by SIGINT/SIGTERM after writing a checkpoint and summary.json.
class InterruptedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Exit codes of the command line, one per class of failure.
enum ExitCode : int {
  kExitOk = 0,
  kExitInput = 2,
  kExitSetup = 3,
  kExitUnstable = 4,
  kExitInterrupted = 5,
  kExitOutput = 6,
  kExitInternal = 10,
};

}  // namespace tlsph
