#pragma once
// Where OMPL's console messages go. OMPL's handler is process-wide, so this is the one place of the core that
// changes global state; call it once at start-up (the planner node routes messages into rosconsole).
// Thread safety: install before planning starts; the sink itself may be called from any planning thread.

#include <functional>
#include <string>

namespace coactive {

enum class OmplLogLevel { kDebug, kInfo, kWarn, kError };

using OmplLogSink = std::function<void(OmplLogLevel level, const std::string& message)>;

/// Sends OMPL messages at or above `min_level` to `sink` (never to stdout); others are dropped.
void routeOmplLogging(OmplLogSink sink, OmplLogLevel min_level = OmplLogLevel::kWarn);

/// Sends OMPL warnings and errors to stderr and drops the rest, unless routeOmplLogging() was called before.
/// The Planner calls this on construction so that library users never get OMPL chatter on stdout.
void ensureOmplLoggingRouted();

}  // namespace coactive
