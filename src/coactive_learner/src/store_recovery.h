#pragma once
// Recovery's analysis of a store directory (weight_store.h, rules R1-R6), internal to the weight store. It reads
// and changes nothing: it restores the state in memory and says what open() must do on disk (files to delete,
// move aside or cut, where appends continue), or describes the damage. WeightStore::recover applies the plan;
// WeightStore::check only reports it.

#include <cstdint>
#include <string>
#include <vector>

#include "coactive_core/status.h"
#include "coactive_learner/store_format.h"
#include "coactive_learner/store_state.h"
#include "coactive_learner/weight_store.h"

namespace coactive {
namespace store {

/// A file recovery moves aside whole, and the report issue that describes it.
struct AsideFile {
  std::string name;
  std::size_t issue = 0;  ///< index into RecoveryReport::issues
};

struct RecoveryPlan {
  RecoveryReport report;           ///< moved_to fields are filled when the plan is applied
  StoreState state;                ///< the surviving state, before any repair
  std::uint64_t snapshot_seq = 0;  ///< seq of the snapshot the state was built on (0 if none)
  bool have_manifest = false;      ///< a MANIFEST that decodes
  Manifest manifest;
  bool legacy = false;  ///< no MANIFEST and only format 1 files (R5), a new directory included
  std::vector<std::string> temp_files;
  std::vector<AsideFile> corrupt_snapshots;
  /// The first bad byte of a journal in the directory: a torn tail (R4, R5), or with repair the damage (R6).
  /// The bytes from cut_offset on are moved aside; with cut_offset below the header, the whole file.
  std::string cut_file;
  std::uint64_t cut_offset = 0;
  std::uint64_t cut_file_size = 0;
  std::size_t cut_issue = 0;
  std::vector<AsideFile> journals_aside;  ///< repair: journals after the damage, moved aside whole
  /// The newest journal left in the directory (appends continue in it), 0 if none; its format and size after the
  /// cut.
  std::uint64_t newest_journal = 0;
  std::uint16_t newest_format = 0;
  std::uint64_t newest_size = 0;
  /// Damage: the highest seq that may have been acknowledged (R6's B).
  std::uint64_t bound_seq = 0;
};

/// Analyses `directory` (which must exist). Errors: I/O, kDimensionMismatch, a format this build does not read;
/// damage is not an error but described in report (report.damaged(), report.damage_summary).
Result<RecoveryPlan> planRecovery(const std::string& directory, const WeightStoreSettings& settings);

}  // namespace store
}  // namespace coactive
