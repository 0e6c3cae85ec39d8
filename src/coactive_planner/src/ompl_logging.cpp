#include "coactive_planner/ompl_logging.h"

#include <ompl/util/Console.h>

#include <iostream>
#include <mutex>

namespace coactive {
namespace {

class SinkHandler : public ompl::msg::OutputHandler {
 public:
  void set(OmplLogSink sink) {
    std::lock_guard<std::mutex> lock(mutex_);
    sink_ = std::move(sink);
  }

  void log(const std::string& text, ompl::msg::LogLevel level, const char* /*filename*/, int /*line*/) override {
    OmplLogLevel mapped = OmplLogLevel::kError;
    switch (level) {
      case ompl::msg::LOG_DEV2:
      case ompl::msg::LOG_DEV1:
      case ompl::msg::LOG_DEBUG:
        mapped = OmplLogLevel::kDebug;
        break;
      case ompl::msg::LOG_INFO:
        mapped = OmplLogLevel::kInfo;
        break;
      case ompl::msg::LOG_WARN:
        mapped = OmplLogLevel::kWarn;
        break;
      default:
        mapped = OmplLogLevel::kError;
        break;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (sink_) sink_(mapped, text);
  }

 private:
  std::mutex mutex_;
  OmplLogSink sink_;
};

SinkHandler& handler() {
  static SinkHandler instance;
  return instance;
}

std::mutex& routeMutex() {
  static std::mutex mutex;
  return mutex;
}

bool routed = false;

ompl::msg::LogLevel toOmpl(OmplLogLevel level) {
  switch (level) {
    case OmplLogLevel::kDebug:
      return ompl::msg::LOG_DEBUG;
    case OmplLogLevel::kInfo:
      return ompl::msg::LOG_INFO;
    case OmplLogLevel::kWarn:
      return ompl::msg::LOG_WARN;
    case OmplLogLevel::kError:
      return ompl::msg::LOG_ERROR;
  }
  return ompl::msg::LOG_WARN;
}

}  // namespace

void routeOmplLogging(OmplLogSink sink, OmplLogLevel min_level) {
  std::lock_guard<std::mutex> lock(routeMutex());
  handler().set(std::move(sink));
  ompl::msg::useOutputHandler(&handler());
  ompl::msg::setLogLevel(toOmpl(min_level));
  routed = true;
}

void ensureOmplLoggingRouted() {
  std::lock_guard<std::mutex> lock(routeMutex());
  if (routed) return;
  handler().set([](OmplLogLevel level, const std::string& message) {
    std::cerr << (level == OmplLogLevel::kError ? "OMPL error: " : "OMPL warning: ") << message << '\n';
  });
  ompl::msg::useOutputHandler(&handler());
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  routed = true;
}

}  // namespace coactive
