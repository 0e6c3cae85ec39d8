#include "coactive_learner/store_io.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>

namespace coactive {
namespace store {
namespace io {

int injected(const FaultHook& hook, StoreIo op) { return hook ? hook(op) : 0; }

Status ioError(const std::string& what, const std::string& path, int err) {
  return Status::error(StatusCode::kStoreError, what + " " + path + ": " + std::strerror(err));
}

namespace {

/// Reads from `fd` (just opened) until the end of the file or `max_bytes`, then closes it.
Status readUpTo(int fd, const std::string& path, std::size_t max_bytes, std::string* out) {
  out->clear();
  char buffer[1 << 16];
  while (out->size() < max_bytes) {
    const ssize_t n = ::read(fd, buffer, std::min(sizeof buffer, max_bytes - out->size()));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      return ioError("cannot read", path, err);
    }
    if (n == 0) break;
    out->append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return Status::success();
}

}  // namespace

Status readFile(const std::string& path, std::string* out) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return ioError("cannot open", path, errno);
  return readUpTo(fd, path, std::numeric_limits<std::size_t>::max(), out);
}

Status readFilePrefix(const std::string& path, std::size_t max_bytes, std::string* out) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return ioError("cannot open", path, errno);
  return readUpTo(fd, path, max_bytes, out);
}

std::uint64_t fileSize(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
}

Status truncateFile(const std::string& path, std::uint64_t size, const FaultHook& hook) {
  int err = injected(hook, StoreIo::kJournalTruncate);
  if (err == 0) {
    int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0 || ::ftruncate(fd, static_cast<off_t>(size)) != 0 || ::fsync(fd) != 0) err = errno;
    if (fd >= 0) ::close(fd);
  }
  return err == 0 ? Status::success() : ioError("cannot truncate", path, err);
}

Status removeFile(const std::string& path, const FaultHook& hook) {
  int err = injected(hook, StoreIo::kRemove);
  if (err == 0 && ::unlink(path.c_str()) != 0) err = errno;
  return err == 0 ? Status::success() : ioError("cannot remove", path, err);
}

int pwriteAll(int fd, const char* data, std::size_t size, std::uint64_t offset) {
  while (size > 0) {
    ssize_t n = ::pwrite(fd, data, size, static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return EIO;
    data += n;
    size -= static_cast<std::size_t>(n);
    offset += static_cast<std::uint64_t>(n);
  }
  return 0;
}

Status syncDirectory(const std::string& directory, const FaultHook& hook) {
  if (int err = injected(hook, StoreIo::kDirectorySync)) return ioError("cannot fsync directory", directory, err);
  int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return ioError("cannot open directory", directory, errno);
  int rc = ::fsync(fd);
  int err = errno;
  ::close(fd);
  if (rc != 0) return ioError("cannot fsync directory", directory, err);
  return Status::success();
}

Status listDirectory(const std::string& directory, std::vector<std::string>* names) {
  DIR* dir = ::opendir(directory.c_str());
  if (!dir) return ioError("cannot list directory", directory, errno);
  names->clear();
  errno = 0;
  while (dirent* entry = ::readdir(dir)) {
    std::string name = entry->d_name;
    if (name != "." && name != "..") names->push_back(name);
  }
  int err = errno;
  ::closedir(dir);
  if (err != 0) return ioError("cannot list directory", directory, err);
  return Status::success();
}

AtomicWrite writeFileAtomically(const std::string& directory, const std::string& name, const std::string& data,
                                const FaultHook& hook) {
  const std::string final_path = directory + "/" + name;
  const std::string tmp_path = final_path + ".tmp";
  AtomicWrite result;
  auto fail = [&](const std::string& what, int err) {
    ::unlink(tmp_path.c_str());
    result.status = ioError(what, tmp_path, err);
    return result;
  };
  int fd = ::open(tmp_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return fail("cannot create", errno);
  int err = injected(hook, StoreIo::kFileWrite);
  if (err == 0) err = pwriteAll(fd, data.data(), data.size(), 0);
  if (err == 0) {
    err = injected(hook, StoreIo::kFileSync);
    if (err == 0 && ::fsync(fd) != 0) err = errno;
    if (err != 0) {
      ::close(fd);
      return fail("cannot fsync", err);
    }
  } else {
    ::close(fd);
    return fail("cannot write", err);
  }
  if (::close(fd) != 0) return fail("cannot close", errno);
  err = injected(hook, StoreIo::kRename);
  if (err == 0 && ::rename(tmp_path.c_str(), final_path.c_str()) != 0) err = errno;
  if (err != 0) return fail("cannot rename to " + name + ":", err);
  result.renamed = true;
  result.status = syncDirectory(directory, hook);
  return result;
}

Status renameDurably(const std::string& from_dir, const std::string& from_name, const std::string& to_dir,
                     const std::string& to_name, const FaultHook& hook) {
  const std::string from = from_dir + "/" + from_name;
  const std::string to = to_dir + "/" + to_name;
  int err = injected(hook, StoreIo::kRename);
  if (err == 0 && ::rename(from.c_str(), to.c_str()) != 0) err = errno;
  if (err != 0) return ioError("cannot rename " + from + " to", to, err);
  Status status = syncDirectory(to_dir, hook);
  if (status.ok() && to_dir != from_dir) status = syncDirectory(from_dir, hook);
  return status;
}

std::string quarantineName(const std::string& directory, const std::string& name) {
  for (int n = 1;; ++n) {
    std::string candidate = name + ".corrupt-" + std::to_string(n);
    struct stat st;
    if (::lstat((directory + "/" + candidate).c_str(), &st) != 0 && errno == ENOENT) return candidate;
  }
}

}  // namespace io
}  // namespace store
}  // namespace coactive
