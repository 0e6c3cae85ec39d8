#pragma once
// The in-memory state of the weight store (internal to it; installed only because its tests use it): every
// profile's history, the seq of the newest record, the version floor of new profiles and the idempotency window of
// recent feedback request ids. Recovery rebuilds it from a snapshot and the journal records after it; the store
// applies each record to it after the record is durable. Not thread-safe; WeightStore guards it.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>

#include "coactive_core/status.h"
#include "coactive_learner/store_format.h"

namespace coactive {
namespace store {

/// The last `capacity` feedbacks that carried a request id, oldest first, with the version each created.
class RequestIdWindow {
 public:
  explicit RequestIdWindow(std::size_t capacity = 0) : capacity_(capacity) {}

  /// Drops the oldest entries beyond the new capacity (0 keeps none).
  void setCapacity(std::size_t capacity);
  /// Appends an entry, dropping the oldest beyond the capacity.
  void add(RequestIdEntry entry);
  /// The entry of (profile, request_id), or nullptr.
  const RequestIdEntry* find(const std::string& profile, const std::string& request_id) const;
  const std::deque<RequestIdEntry>& entries() const { return entries_; }

 private:
  static std::string key(const std::string& profile, const std::string& request_id);
  void evict();

  std::size_t capacity_;
  std::deque<RequestIdEntry> entries_;
  std::unordered_map<std::string, std::uint64_t> index_;  ///< key -> seq of its entry (entries_ ascend in seq)
};

/// Everything the store serves, rebuilt at open and changed by each record.
struct StoreState {
  SnapshotProfiles profiles;
  std::uint64_t seq = 0;            ///< the newest record applied
  std::uint64_t version_floor = 0;  ///< a new profile's first change is version_floor + 1
  RequestIdWindow request_ids;

  /// The version the next change of `profile` gets (version_floor + 1 for a new profile).
  std::uint64_t nextVersion(const std::string& profile) const;
  /// A version of a profile; nullptr if the profile or the version does not exist (never had it, or lost).
  std::shared_ptr<const WeightVersion> find(const std::string& profile, std::uint64_t version) const;
  /// Empty if `record` may follow the state (seq + 1, the profile's next version, a valid profile name, weights
  /// of the given lengths and finite, a rollback to an existing earlier version); else what is wrong.
  std::string check(const Record& record, std::size_t dim_object, std::size_t dim_environment) const;
  /// Applies a record that passed check(): the new version, seq, and the request id if any.
  void apply(const Record& record);
  /// Repair: no version number up to `bound_seq - seq` above each profile's current next version (nor below the
  /// floor for new profiles) is ever given out, and seq continues at bound_seq. No-op if bound_seq <= seq.
  void skipTo(std::uint64_t bound_seq);

  /// The state as a snapshot (format 2) and back.
  Snapshot toSnapshot(std::uint32_t dim_object, std::uint32_t dim_environment) const;
  static StoreState fromSnapshot(Snapshot snapshot, std::size_t request_id_window);
};

}  // namespace store
}  // namespace coactive
