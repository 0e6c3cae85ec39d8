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
