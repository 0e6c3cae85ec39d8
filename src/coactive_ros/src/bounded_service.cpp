#include "coactive_ros/bounded_service.h"

#include <malloc.h>

namespace coactive {
namespace bounded {

void releaseMemory() { ::malloc_trim(0); }

Status refusal(StatusCode code, const std::string& service, const std::string& why) {
  ROS_WARN_STREAM_NAMED("coactive.ros.bounded_service", service << ": refused a request: " << why);
  return Status::error(code, why);
}

}  // namespace bounded
}  // namespace coactive
