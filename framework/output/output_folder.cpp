#include "framework/output/output_folder.hpp"

#include <filesystem>
#include <stdexcept>

#include "framework/errors.hpp"
#include "framework/output/atomic_file.hpp"

namespace tlsph {
namespace fs = std::filesystem;

namespace {

// True if `inner` is `outer` or lies inside it (both made absolute, symlinks resolved).
bool within(const fs::path& inner, const fs::path& outer) {
  const fs::path a = fs::weakly_canonical(fs::absolute(inner));
  fs::path b = fs::weakly_canonical(fs::absolute(outer));
  if (!b.has_filename() && b.has_relative_path()) b = b.parent_path();  // "dir/" -> "dir"
  auto ia = a.begin();
  for (const auto& part : b) {
    if (ia == a.end() || *ia != part) return false;
    ++ia;
  }
  return true;
}

}  // namespace

namespace {

// Runs `body`, turning the file system's errors into InputErrors naming -o.
template <class Body>
auto asInputErrors(const std::string& named, Body&& body) {
  try {
    return body();
  } catch (const fs::filesystem_error& e) {
    // Permissions, a vanished working directory, a path under /proc: the system's reason.
    throw InputError(named + "cannot prepare the output folder: " + e.code().message() + " (" +
                     e.what() + ")");
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError(named + "cannot write into the output folder: " + e.what());
  }
}

}  // namespace

bool checkOutputFolder(const std::string& dir, bool overwrite, const std::string& caseFile) {
  const fs::path d(dir);
  const std::string named = "-o " + dir + ": ";
  return asInputErrors(named, [&] {
    const fs::file_status status = fs::status(d);
    if (fs::exists(status) && !fs::is_directory(status))
      throw InputError(named + "found a file, expected an output folder (a directory) or a new "
                       "name");
    if (!fs::exists(status) || fs::is_empty(d)) return false;
    if (!overwrite)
      throw InputError("output folder '" + dir +
                       "' exists and is not empty: choose another with -o, replace it with "
                       "--overwrite, or continue it with --restart");
    if (within(fs::current_path(), d))
      throw InputError(named + "--overwrite would delete the working directory (or a folder "
                       "holding it); expected a folder of its own for the outputs");
    if (!caseFile.empty() && within(caseFile, d))
      throw InputError(named + "--overwrite would delete the case file '" + caseFile +
                       "', which is inside it; expected a folder of its own for the outputs");
    if (!fs::exists(d / kOutputFolderMarker) && !fs::exists(d / "summary.json"))
      throw InputError(named + "--overwrite replaces only a folder tlsph wrote (with its " +
                       std::string(kOutputFolderMarker) +
                       " marker or a summary.json); this one has neither, so it may hold "
                       "other files: choose another folder, or empty it yourself");
    return true;
  });
}

void prepareOutputFolder(const std::string& dir, bool overwrite, const std::string& caseFile) {
  const fs::path d(dir);
  const bool replace = checkOutputFolder(dir, overwrite, caseFile);
  asInputErrors("-o " + dir + ": ", [&] {
    if (replace) fs::remove_all(d);
    fs::create_directories(d);
    writeTextAtomically((d / kOutputFolderMarker).string(),
                        "This folder was written by tlsph; `tlsph run ... --overwrite` may "
                        "replace it.\n");
  });
}

}  // namespace tlsph
