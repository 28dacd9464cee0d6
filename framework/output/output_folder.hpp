#pragma once
// The output folder of a run (-o): created, or replaced with --overwrite, and marked as written
// by tlsph. --overwrite deletes a folder recursively, so it only does so for a folder tlsph
// wrote: one that holds the marker file (every run writes it first) or, for folders of older
// versions, a summary.json. A folder holding the case file, the working directory or one of
// its parents is never replaced. Errors are InputError naming -o, the folder and the reason.
#include <string>

namespace tlsph {

// The marker's name inside an output folder.
inline constexpr const char* kOutputFolderMarker = ".tlsph-output";

// The checks of prepareOutputFolder, without touching anything: true if `dir` is a non-empty
// folder it would replace (a study checks all its run folders before the first run).
bool checkOutputFolder(const std::string& dir, bool overwrite, const std::string& caseFile);

// Makes `dir` an empty output folder marked as tlsph's. Refuses a non-empty folder unless
// `overwrite` and the folder is tlsph's (above); refuses a path that is a file. `caseFile`
// (may be empty) is the case being run.
void prepareOutputFolder(const std::string& dir, bool overwrite, const std::string& caseFile);

}  // namespace tlsph
