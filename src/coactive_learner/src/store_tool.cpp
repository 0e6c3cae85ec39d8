#include "coactive_learner/store_tool.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "coactive_learner/weight_store.h"

namespace coactive {
namespace {

constexpr char kUsage[] =
    "usage: coactive_store_tool check|repair DIR [--dims N_OBJECT N_ENVIRONMENT]\n"
    "  check   print what opening the store would restore, or its damage; changes nothing (exit 1 if damaged)\n"
    "  repair  keep the records before the damage, move the damaged files aside, and continue past every seq that\n"
    "          may have been acknowledged, so that no version number is reused\n";

bool parseCount(const std::string& text, std::size_t* out) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 9) return false;
  *out = static_cast<std::size_t>(std::strtoul(text.c_str(), nullptr, 10));
  return *out > 0;
}

void printIssues(const RecoveryReport& report, std::ostream& out) {
  for (const RecoveryIssue& issue : report.issues) {
    out << "  " << (issue.damage ? "DAMAGE " : "") << recoveryIssueKindName(issue.kind) << ": " << issue.file;
    if (issue.offset > 0) out << " at offset " << issue.offset;
    if (issue.bytes > 0) out << " (" << issue.bytes << " bytes)";
    out << ": " << issue.reason;
    if (!issue.moved_to.empty()) out << " -> " << issue.moved_to;
    out << "\n";
  }
}

}  // namespace

std::string storeToolCommand() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path tool = self.parent_path() / "coactive_store_tool";
    if (::access(tool.c_str(), X_OK) == 0) return tool.string();
  }
  return "rosrun coactive_learner coactive_store_tool";
}

std::string damagedStoreMessage(const std::string& directory, const RecoveryReport& report, const std::string& tool) {
  return report.damage_summary +
         ".\nThe node does not start on a damaged store, so that no acknowledged version is silently lost or reused."
         "\n  inspect (changes nothing): " +
         tool + " check " + directory + "\n  repair, then start the node again: " + tool + " repair " + directory;
}

int runStoreTool(const std::vector<std::string>& args, std::pair<std::size_t, std::size_t> default_dims,
                 std::ostream& out, std::ostream& err) {
  WeightStoreSettings settings;
  settings.dim_object = default_dims.first;
  settings.dim_environment = default_dims.second;
  const bool dims = args.size() == 5 && args[2] == "--dims";
  if ((args.size() != 2 && !dims) || (args[0] != "check" && args[0] != "repair") ||
      (dims && (!parseCount(args[3], &settings.dim_object) || !parseCount(args[4], &settings.dim_environment)))) {
    err << kUsage;
    return 2;
  }
  const std::string& directory = args[1];
  if (args[0] == "check") {
    Result<RecoveryReport> report = WeightStore::check(directory, settings);
    if (!report.ok()) {
      err << "coactive_store_tool: " << report.status().toString() << "\n";
      return 2;
    }
    if (report->damaged()) {
      out << directory << ": DAMAGED\n" << report->damage_summary << "\nissues:\n";
      printIssues(report.value(), out);
      return 1;
    }
    out << directory << ": OK (" << (report->clean() ? "clean" : "recoverable") << "): " << report->summary() << "\n";
    printIssues(report.value(), out);
    return 0;
  }
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) {
    err << "coactive_store_tool: no store directory " << directory << "\n";  // repair never creates a store
    return 2;
  }
  settings.repair_damage = true;
  Result<std::unique_ptr<WeightStore>> store = WeightStore::open(directory, settings);
  if (!store.ok()) {
    err << "coactive_store_tool: " << store.status().toString() << "\n";
    return 2;
  }
  const RecoveryReport& report = store.value()->recoveryReport();
  out << directory << ": " << (report.repaired ? "REPAIRED" : "nothing to repair") << ": " << report.summary() << "\n";
  printIssues(report, out);
  if (!store.value()->lastMaintenanceStatus().ok()) {
    out << "note: cleaning up obsolete files failed: " << store.value()->lastMaintenanceStatus().toString() << "\n";
  }
  return 0;
}

}  // namespace coactive
