#pragma once
// coactive_store_tool: the operator's way out of a damaged weight store (weight_store.h, R4 and R6).
//   coactive_store_tool check DIR [--dims N_OBJECT N_ENVIRONMENT]    what open() would restore, or the damage;
//                                                                    changes nothing. Exit 0 healthy, 1 damaged.
//   coactive_store_tool repair DIR [--dims N_OBJECT N_ENVIRONMENT]   moves the damaged bytes and later journals
//                                                                    aside and continues past every seq that may
//                                                                    have been acknowledged. Exit 0 repaired (or
//                                                                    nothing to repair).
// Exit 2: usage error, or the store cannot be read (I/O, locked by a running node, other dimensions).
// The dimensions default to `default_dims` (the learner's 196 / 75).

#include <cstddef>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace coactive {

struct RecoveryReport;

/// The tool as a command: the coactive_store_tool next to the running program (learner_node and the tool are
/// installed side by side) as an absolute path, else "rosrun coactive_learner coactive_store_tool".
std::string storeToolCommand();
/// What a node says when it refuses a damaged store: the damage, and the exact check and repair commands.
std::string damagedStoreMessage(const std::string& directory, const RecoveryReport& report, const std::string& tool);

/// Runs the tool on `args` (without the program name); output to `out`, errors to `err`; returns the exit code.
int runStoreTool(const std::vector<std::string>& args, std::pair<std::size_t, std::size_t> default_dims,
                 std::ostream& out, std::ostream& err);

}  // namespace coactive
