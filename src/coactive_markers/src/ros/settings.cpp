#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>
#include <sstream>

#include "coactive_markers/marker_server.h"
#include "coactive_markers/names.h"
#include "coactive_ros/ros_params.h"

namespace coactive {
namespace markers {
namespace {

using XmlRpc::XmlRpcValue;
using namespace ros_params;

Status readTaskFiles(const ros::NodeHandle& nh, std::vector<std::string>* out) {
  XmlRpcValue v;
  if (nh.getParam(marker_names::kTaskFilesParam, v)) {
    if (v.getType() == XmlRpcValue::TypeString) {
      // roslaunch passes a space-separated list as one string when given through an <arg>.
      std::istringstream words(static_cast<std::string>(v));
      for (std::string file; words >> file;) out->push_back(file);
    } else if (v.getType() == XmlRpcValue::TypeArray) {
      for (int i = 0; i < v.size(); ++i) {
        if (v[i].getType() != XmlRpcValue::TypeString) {
          return badParam(nh, marker_names::kTaskFilesParam, "entry " + std::to_string(i) + " is not a string");
        }
        out->push_back(static_cast<std::string>(v[i]));
      }
    } else {
      return badParam(nh, marker_names::kTaskFilesParam, "must be a list of file paths");
    }
  } else {
    std::string file;
    Status status = readString(nh, marker_names::kTaskFileParam, &file);
    if (!status.ok()) return status;
    if (!file.empty()) out->push_back(file);
  }
  if (out->empty()) {
    return badParam(nh, marker_names::kTaskFilesParam,
                    std::string("missing: set it (a list) or ~") + marker_names::kTaskFileParam);
  }
  return Status::success();
}

}  // namespace

Result<MarkerServerSettings> loadMarkerServerSettings(const ros::NodeHandle& nh) {
  namespace n = marker_names;
  MarkerServerSettings s;
  int count = static_cast<int>(s.session.sampling.count);
  int seed = static_cast<int>(s.session.sampling.seed);
  int waypoints = static_cast<int>(s.session.sampling.num_waypoints);
  for (const Status& status : {
           readTaskFiles(nh, &s.task_files),
           readString(nh, n::kProfileParam, &s.session.profile),
           readInt(nh, n::kNumCandidatesParam, 1, 10000, &count),
           readInt(nh, n::kSeedParam, 0, 1 << 30, &seed),
           readDouble(nh, n::kTimeBudgetParam, 0.0, 600.0, &s.session.sampling.time_budget),
           readInt(nh, n::kNumWaypointsParam, 0, 10000, &waypoints),
           readInt(nh, n::kWaypointStrideParam, 1, 1000, &s.display.waypoint_stride),
           readBool(nh, n::kAnimateParam, &s.animate),
           readDouble(nh, n::kAnimationRateParam, 0.1, 200.0, &s.animation_rate),
           readNumberMap(nh, n::kHeldJointsParam, &s.held_joint_positions),
           readDouble(nh, n::kServiceTimeoutParam, 0.0, 3600.0, &s.service_timeout),
           readString(nh, n::kRobotNamespaceParam, &s.robot_namespace),
           readDouble(nh, n::kRobotSpeedParam, 0.01, 10.0, &s.robot_speed),
           readDouble(nh, n::kPreviewIntervalParam, 0.0, 10.0, &s.preview_interval),
           readString(nh, n::kBaseLinkParam, &s.base_link),
           readInt(nh, n::kProposeSeedsParam, 0, 10, &s.session.propose_seeds),
           readBool(nh, n::kRefineCorrectionsParam, &s.session.refine_corrections),
       }) {
    if (!status.ok()) return status;
  }
  if (s.session.profile.empty()) return badParam(nh, n::kProfileParam, "must not be empty");
  s.display.robot_menu = !s.robot_namespace.empty();
  s.session.sampling.count = static_cast<std::uint32_t>(count);
  s.session.sampling.seed = static_cast<std::uint32_t>(seed);
  s.session.sampling.num_waypoints = static_cast<std::uint32_t>(waypoints);
  return s;
}

}  // namespace markers
}  // namespace coactive
