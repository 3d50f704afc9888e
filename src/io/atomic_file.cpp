// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// POSIX implementation of the atomic file write (open, write, fsync, rename)
// and of the run-folder creation. std::ofstream cannot fsync, so the write
// uses file descriptors directly; everything else is std::filesystem.
#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace debond {
namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path, int err) {
  throw std::runtime_error(what + " '" + path.string() + "': " + std::strerror(err));
}

// fsync of the folder makes the rename itself durable; failure here is not
// fatal (some file systems refuse fsync on folders), so it is best effort.
void syncFolder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

// Claim `dir` with one mkdir: true if this call created it, false if the name
// is taken (by a folder or a file), throws on any other failure.
bool claimFolder(const std::filesystem::path& dir) {
  if (::mkdir(dir.c_str(), 0755) == 0) return true;
  if (errno == EEXIST) return false;
  fail("cannot create run folder", dir, errno);
}

// A path with a NUL byte would be cut short at it by every system call.
void refuseNul(const std::filesystem::path& path) {
  if (path.native().find('\0') != std::string::npos)
    throw std::invalid_argument("the path '" + std::string(path.native().c_str()) +
                                "...' contains a NUL byte");
}

}  // namespace

void writeFileAtomic(const std::filesystem::path& path, std::string_view content) {
  refuseNul(path);
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot create", tmp, errno);
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      fail("cannot write", tmp, err);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail("cannot sync", tmp, err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail("cannot rename onto", path, err);
  }
  syncFolder(path.parent_path());
}

std::filesystem::path makeRunDirectory(const std::filesystem::path& base, ExistingRunDir ifExists) {
  namespace fs = std::filesystem;
  if (base.empty()) throw std::runtime_error("makeRunDirectory: empty path");
  refuseNul(base);
  // A trailing slash would make "runs/x/" + "-2" a child of x; drop it.
  fs::path clean = base;
  if (!clean.has_filename()) clean = clean.parent_path();
  if (clean.has_parent_path()) fs::create_directories(clean.parent_path());

  // One mkdir per candidate: it fails without touching anything when the name
  // is taken, so two runs started at once get different folders.
  if (claimFolder(clean)) return clean;
  if (ifExists == ExistingRunDir::Refuse) {
    throw std::runtime_error("run folder '" + clean.string() +
                             "' already exists; choose another name or remove it");
  }
  constexpr int kMaxSuffix = 100000;
  for (int k = 2; k <= kMaxSuffix; ++k) {
    fs::path candidate = clean;
    candidate += '-';
    candidate += std::to_string(k);
    if (claimFolder(candidate)) return candidate;
  }
  throw std::runtime_error("no free run folder name after '" + clean.string() + "-" +
                           std::to_string(kMaxSuffix) + "'");
}

std::string readFile(const std::filesystem::path& path) {
  refuseNul(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + path.string() + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return std::move(ss).str();
}

}  // namespace debond
