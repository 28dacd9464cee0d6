#include "framework/output/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "framework/errors.hpp"

namespace tlsph {

namespace {

[[noreturn]] void failSys(const std::string& what, const std::string& path) {
  const std::string reason = std::strerror(errno);
  throw OutputError("cannot " + what + " '" + path + "': " + reason + freeSpaceNote(path));
}

// Closes a file descriptor on every exit path.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
  int release() {
    int f = fd;
    fd = -1;
    return f;
  }
};

// Writes all of `data` to `fd`, retrying short writes and EINTR. False (errno set) on failure.
bool writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

void syncFile(const std::string& path) {
  Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (f.fd < 0) failSys("open (to sync)", path);
  if (::fsync(f.fd) != 0) failSys("fsync", path);
  if (::close(f.release()) != 0) failSys("close", path);
}

// Makes the rename itself durable: the directory entry lives in the parent directory. Best
// effort: some file systems refuse fsync on directories, which does not affect atomicity.
void syncParentDirectory(const std::string& path) {
  std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) parent = ".";
  Fd d{::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
  if (d.fd >= 0) ::fsync(d.fd);
}

}  // namespace

std::string freeSpaceNote(const std::string& path) {
  std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) parent = ".";
  struct statvfs fs {};
  if (::statvfs(parent.c_str(), &fs) != 0) return "";
  const double bytes = static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
  std::ostringstream os;
  os.precision(3);
  os << " (";
  if (bytes < 1e6)
    os << bytes / 1e3 << " kB";
  else
    os << bytes / 1e6 << " MB";
  os << " free on its file system)";
  return os.str();
}

std::string temporaryPath(const std::string& path) {
  return path + ".tmp-" + std::to_string(::getpid());
}

void removeStaleTemporaries(const std::string& dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const auto at = name.rfind(".tmp-");
    if (at == std::string::npos || at + 5 == name.size()) continue;
    if (name.find_first_not_of("0123456789", at + 5) != std::string::npos) continue;
    std::filesystem::remove(entry.path(), ec);
  }
}

void writeAtomically(const std::string& path,
                     const std::function<void(const std::string& tmp)>& write) {
  const std::string tmp = temporaryPath(path);
  try {
    write(tmp);
    syncFile(tmp);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) failSys("rename '" + tmp + "' onto", path);
  } catch (...) {
    std::remove(tmp.c_str());  // may not exist if `write` failed before creating it
    throw;
  }
  syncParentDirectory(path);
}

void writeTextAtomically(const std::string& path, const std::string& text) {
  writeAtomically(path, [&](const std::string& tmp) {
    Fd f{::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)};
    if (f.fd < 0) failSys("create", tmp);
    if (!writeAll(f.fd, text.data(), text.size())) failSys("write", tmp);
    if (::close(f.release()) != 0) failSys("close", tmp);
  });
}

void appendRecord(const std::string& path, const std::string& record) {
  Fd f{::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC)};
  if (f.fd < 0) failSys("open (to append)", path);
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) failSys("stat", path);
  if (!writeAll(f.fd, record.data(), record.size())) {
    int err = errno;
    // Roll back a partial record; if even that fails the error below still names the file.
    [[maybe_unused]] int rc = ::ftruncate(f.fd, st.st_size);
    errno = err;
    failSys("append to", path);
  }
  if (::close(f.release()) != 0) failSys("close", path);
}

}  // namespace tlsph
