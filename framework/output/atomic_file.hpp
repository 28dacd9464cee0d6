#pragma once
// Crash-safe file replacement, used by every output writer: the content is written to
// `path + ".tmp-<pid>"`, flushed to disk, then renamed onto `path`. rename(2) is atomic on POSIX
// file systems, so readers (ParaView, a restart, a plotting script) only ever see the previous
// complete file or the new complete file, never a truncated one.
#include <functional>
#include <string>

namespace tlsph {

// The temporary name a file is written under before the rename ("<path>.tmp-<pid>"; the pid
// keeps two runs writing into the same directory from clobbering each other's temporaries).
std::string temporaryPath(const std::string& path);

// Removes the temporaries (<name>.tmp-<digits>) in `dir` that a process killed while writing
// left behind; for a run resuming in `dir`, before it writes anything. Errors are ignored (a
// leftover is only wasted space).
void removeStaleTemporaries(const std::string& dir);

// Calls `write(tmp)`, which must create and close the file `tmp` (writers such as VTK and HDF5
// only take file names), then fsyncs it and renames it onto `path`. If `write` throws, the
// temporary is removed, `path` is left untouched and the exception propagates. Failures of the
// file system are OutputError naming the file, the reason (errno) and the space left.
void writeAtomically(const std::string& path, const std::function<void(const std::string& tmp)>& write);

// " (N MB free on its file system)" (or kB) for the folder of `path`, for the messages of failed
// writes; empty if the file system cannot be asked.
std::string freeSpaceNote(const std::string& path);

// writeAtomically for text held in memory (CSV, JSON, PVD).
void writeTextAtomically(const std::string& path, const std::string& text);

// Appends one complete record (e.g. a CSV line) to an existing file with a single write(2); if
// the write fails part-way (disk full), the file is truncated back to its previous size so no
// partial record is left behind. Used by history.csv so a long run does not rewrite the whole
// file at every row.
void appendRecord(const std::string& path, const std::string& record);

}  // namespace tlsph
