#pragma once
// POSIX file helpers of the weight store (internal to it; installed only because its tests use them):
// whole-file reads, positional writes, fsync of files and directories, atomic file creation. Each takes the
// fault hook so tests can fail any single operation.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "coactive_core/status.h"
#include "coactive_learner/weight_store.h"

namespace coactive {
namespace store {
namespace io {

using FaultHook = std::function<int(StoreIo)>;

/// errno injected by the hook for `op`, or 0.
int injected(const FaultHook& hook, StoreIo op);
/// "what path: strerror(err)" as a kStoreError status.
Status ioError(const std::string& what, const std::string& path, int err);

Status readFile(const std::string& path, std::string* out);
/// The first `max_bytes` bytes of a file (all of it if it is shorter).
Status readFilePrefix(const std::string& path, std::size_t max_bytes, std::string* out);
/// Size of a file in bytes; 0 if it cannot be stat()ed.
std::uint64_t fileSize(const std::string& path);
/// Cuts a file to `size` bytes and fsyncs it (the hook's kJournalTruncate can fail it).
Status truncateFile(const std::string& path, std::uint64_t size, const FaultHook& hook);
/// Unlinks a file (the hook's kRemove can fail it); the caller syncs the directory.
Status removeFile(const std::string& path, const FaultHook& hook);
/// Writes all bytes at `offset` (retrying short writes and EINTR); returns 0 or errno.
int pwriteAll(int fd, const char* data, std::size_t size, std::uint64_t offset);
Status syncDirectory(const std::string& directory, const FaultHook& hook);
/// Names of the entries of a directory (no "." / "..").
Status listDirectory(const std::string& directory, std::vector<std::string>* names);

/// Outcome of writeFileAtomically: `renamed` tells whether the final name may already exist (then a
/// failure was in the directory sync, and the file may or may not survive a power loss).
struct AtomicWrite {
  Status status;
  bool renamed = false;
};
/// Writes `data` to directory/name.tmp, fsyncs it, renames it to directory/name and fsyncs the directory.
/// On a failure before the rename the .tmp is removed.
AtomicWrite writeFileAtomically(const std::string& directory, const std::string& name, const std::string& data,
                                const FaultHook& hook);
/// Renames within or between directories of the same file system, then fsyncs the destination and source
/// directories.
Status renameDurably(const std::string& from_dir, const std::string& from_name, const std::string& to_dir,
                     const std::string& to_name, const FaultHook& hook);
/// First free "<name>.corrupt-<n>" (n >= 1) in the directory.
std::string quarantineName(const std::string& directory, const std::string& name);

}  // namespace io
}  // namespace store
}  // namespace coactive
