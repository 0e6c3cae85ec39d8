#include "coactive_learner/store_state.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "coactive_learner/weight_store.h"

namespace coactive {
namespace store {
namespace {

bool finiteOfLength(const std::vector<double>& values, std::size_t expected) {
  return values.size() == expected &&
         std::all_of(values.begin(), values.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

std::string RequestIdWindow::key(const std::string& profile, const std::string& request_id) {
  // Profile names never contain '\0' (validateProfile), so the key is unambiguous.
  return profile + '\0' + request_id;
}

void RequestIdWindow::setCapacity(std::size_t capacity) {
  capacity_ = capacity;
  evict();
}

void RequestIdWindow::add(RequestIdEntry entry) {
  if (capacity_ == 0) return;
  index_[key(entry.profile, entry.request_id)] = entry.seq;
  entries_.push_back(std::move(entry));
  evict();
}

void RequestIdWindow::evict() {
  while (entries_.size() > capacity_) {
    const RequestIdEntry& oldest = entries_.front();
    auto it = index_.find(key(oldest.profile, oldest.request_id));
    if (it != index_.end() && it->second == oldest.seq) index_.erase(it);
    entries_.pop_front();
  }
}

const RequestIdEntry* RequestIdWindow::find(const std::string& profile, const std::string& request_id) const {
  auto it = index_.find(key(profile, request_id));
  if (it == index_.end()) return nullptr;
  auto entry = std::lower_bound(entries_.begin(), entries_.end(), it->second,
                                [](const RequestIdEntry& e, std::uint64_t seq) { return e.seq < seq; });
  return entry != entries_.end() && entry->seq == it->second ? &*entry : nullptr;
}

std::uint64_t StoreState::nextVersion(const std::string& profile) const {
  auto it = profiles.find(profile);
  return it == profiles.end() ? version_floor + 1 : it->second.next_version;
}

std::shared_ptr<const WeightVersion> StoreState::find(const std::string& profile, std::uint64_t version) const {
  auto it = profiles.find(profile);
  if (it == profiles.end()) return nullptr;
  const auto& versions = it->second.versions;
  if (version < versions.size() && versions[version]->version == version) return versions[version];
  auto v =
      std::lower_bound(versions.begin(), versions.end(), version,
                       [](const std::shared_ptr<const WeightVersion>& w, std::uint64_t n) { return w->version < n; });
  return v != versions.end() && (*v)->version == version ? *v : nullptr;
}

std::string StoreState::check(const Record& record, std::size_t dim_object, std::size_t dim_environment) const {
  const std::string seq_name = "record seq " + std::to_string(record.seq);
  if (record.seq != seq + 1) return seq_name + " where " + std::to_string(seq + 1) + " was expected";
  if (!WeightStore::validateProfile(record.profile, UINT16_MAX).ok()) return "invalid profile name in " + seq_name;
  if (!finiteOfLength(record.weights.object, dim_object) ||
      !finiteOfLength(record.weights.environment, dim_environment)) {
    return "weights of wrong length or not finite in " + seq_name;
  }
  const std::uint64_t expected = nextVersion(record.profile);
  if (record.weights.version != expected) {
    return seq_name + " is version " + std::to_string(record.weights.version) + " of profile '" + record.profile +
           "', expected version " + std::to_string(expected);
  }
  if (record.weights.change == WeightChange::kRollback && (record.weights.source_version >= record.weights.version ||
                                                           !find(record.profile, record.weights.source_version))) {
    return seq_name + " rolls back to a version the profile does not have";
  }
  return std::string();
}

void StoreState::apply(const Record& record) {
  ProfileHistory& history = profiles[record.profile];
  if (history.versions.empty()) {
    auto zeros = std::make_shared<WeightVersion>();
    zeros->object.assign(record.weights.object.size(), 0.0);
    zeros->environment.assign(record.weights.environment.size(), 0.0);
    history.versions.push_back(std::move(zeros));
  }
  auto version = std::make_shared<WeightVersion>(record.weights);
  version->seq = record.seq;
  history.versions.push_back(std::move(version));
  history.next_version = record.weights.version + 1;
  seq = record.seq;
  if (!record.request_id.empty()) {
    request_ids.add({record.profile, record.request_id, record.weights.version, record.seq});
  }
}

void StoreState::skipTo(std::uint64_t bound_seq) {
  if (bound_seq <= seq) return;
  const std::uint64_t skipped = bound_seq - seq;
  for (auto& entry : profiles) entry.second.next_version += skipped;
  version_floor += skipped;
  seq = bound_seq;
}

Snapshot StoreState::toSnapshot(std::uint32_t dim_object, std::uint32_t dim_environment) const {
  Snapshot s;
  s.format = kFormatVersion;
  s.dim_object = dim_object;
  s.dim_environment = dim_environment;
  s.last_seq = seq;
  s.version_floor = version_floor;
  s.profiles = profiles;
  s.request_ids.assign(request_ids.entries().begin(), request_ids.entries().end());
  return s;
}

StoreState StoreState::fromSnapshot(Snapshot snapshot, std::size_t request_id_window) {
  StoreState state;
  state.profiles = std::move(snapshot.profiles);
  state.seq = snapshot.last_seq;
  state.version_floor = snapshot.version_floor;
  state.request_ids.setCapacity(request_id_window);
  for (RequestIdEntry& entry : snapshot.request_ids) state.request_ids.add(std::move(entry));
  return state;
}

}  // namespace store
}  // namespace coactive
