#pragma once
// Builds the marker display from core types: the scene (a MarkerArray), the top three trajectories as menu-carrying
// interactive paths, 6-DoF waypoint markers, the pending correction and a task menu. ROS-light: uses only the
// visualization_msgs message types, no roscpp; pure functions, safe to call from any thread.
//
// Marker names and menu entry ids are the protocol with Rviz (and with any client that publishes
// visualization_msgs/InteractiveMarkerFeedback the way Rviz does):
//   path_rank_<k>    k = 1, 2, 3 (the shown slots: the top, then two lower ranks, 2-3 or a later page); MENU
//                    control; entries kPreferEntry (k > 1 only), kShowOthersEntry (while more ranks exist) and
//                    kNextTaskEntry (and kExecuteEntry on k = 1 when DisplaySettings::robot_menu)
//   waypoint_<j>     j = waypoint index (two digits); 6-DoF move/rotate controls on the held object's pose at j;
//                    entries kSubmitCorrectionEntry, kDiscardCorrectionEntry (only while a correction is pending)
//                    and kNextTaskEntry
//   corrected_path   only while a correction is pending; entries kSubmitCorrectionEntry, kDiscardCorrectionEntry
//   preview_path     only while a waypoint is being dragged: the deformation the drag would give; no menu
//   task_menu        a label above the goal; entries kNextTaskEntry (+ kShowOthersEntry while more ranks exist,
//                    + submit/discard while a correction is pending, + kExecuteEntry with robot_menu)
// buildDisplay() returns the markers together with a MarkerRegistry describing exactly those markers, which is what
// parseFeedback() checks incoming feedback against.

#include <visualization_msgs/InteractiveMarker.h>
#include <visualization_msgs/Marker.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/services.h"
#include "coactive_core/trajectory.h"
#include "coactive_markers/colors.h"

namespace coactive {
namespace markers {

/// Menu entry ids (InteractiveMarker.menu_entries[].id; the same id means the same command on every marker).
enum MenuEntryId : std::uint32_t {
  kPreferEntry = 1,             ///< "prefer this trajectory": re-rank feedback, better = this path
  kNextTaskEntry = 2,           ///< "next task"
  kSubmitCorrectionEntry = 3,   ///< "submit correction": interactive feedback, better = the corrected path
  kDiscardCorrectionEntry = 4,  ///< "discard correction"
  kExecuteEntry = 5,            ///< "execute on robot": play the top trajectory on the robot (robot_menu only)
  kShowOthersEntry = 6,         ///< "show other paths": the lower shown paths move on to the next ranks
};
/// Title of a menu entry as Rviz shows it.
const char* menuEntryTitle(std::uint32_t id);

constexpr char kCorrectedPathMarker[] = "corrected_path";
constexpr char kPreviewPathMarker[] = "preview_path";
constexpr char kTaskMenuMarker[] = "task_menu";
std::string pathMarkerName(int rank);
std::string waypointMarkerName(std::size_t waypoint);

struct DisplaySettings {
  double path_width = 0.015;     ///< m, line width of the paths
  double waypoint_scale = 0.14;  ///< m, size of the 6-DoF waypoint markers
  int waypoint_stride = 5;       ///< a waypoint marker on every stride-th interior waypoint (>= 1)
  bool show_labels = true;       ///< object names above the scene objects
  double goal_alpha = 0.35;      ///< opacity of the held object drawn at its goal
  bool robot_menu = false;       ///< offer "execute on robot" (a robot executes the top trajectory)
};

/// A correction being prepared: the top trajectory deformed (by the planner, which validated it) through every
/// waypoint moved so far; `moved` lists those waypoint indices and `targets` their tool poses, in drag order.
struct Correction {
  Trajectory corrected;
  std::vector<std::size_t> moved;
  std::vector<WaypointTarget> targets;
};

enum class MarkerKind { kPath, kWaypoint, kCorrectedPath, kPreviewPath, kTaskMenu };

/// What one shown interactive marker is, for validating feedback about it.
struct MarkerInfo {
  MarkerKind kind = MarkerKind::kPath;
  int rank = 0;                     ///< kPath: 1, 2 or 3
  std::size_t waypoint = 0;         ///< kWaypoint: waypoint index
  std::vector<std::uint32_t> menu;  ///< menu entry ids the marker offers
  bool movable = false;             ///< has move/rotate controls (accepts POSE_UPDATE)
};
using MarkerRegistry = std::map<std::string, MarkerInfo>;

struct Display {
  std::vector<visualization_msgs::InteractiveMarker> markers;
  MarkerRegistry registry;  ///< one entry per element of `markers`, by name
};

/// Interior waypoint indices that get a 6-DoF marker: stride, 2*stride, ... below num_waypoints - 1.
std::vector<std::size_t> waypointMarkerIndices(std::size_t num_waypoints, int stride);

/// What the paths on show are: the trajectories (the top first, at most three are drawn), their 1-based ranks (the
/// labels; empty: 1, 2, 3) and whether lower ranks beyond them exist ("show other paths" is offered).
struct ShownPaths {
  ShownPaths() = default;
  ShownPaths(std::initializer_list<const Trajectory*> top) : paths(top) {}  ///< ranks 1, 2, 3; nothing further
  ShownPaths(std::vector<const Trajectory*> shown, std::vector<std::size_t> shown_ranks, bool others)
      : paths(std::move(shown)), ranks(std::move(shown_ranks)), other_paths(others) {}

  std::vector<const Trajectory*> paths;
  std::vector<std::size_t> ranks;
  bool other_paths = false;
};

/// The interactive markers for the shown trajectories, an optional pending correction of the top (paths[0]) and the
/// live preview of a drag in progress. Waypoint markers sit on the corrected trajectory while a correction is
/// pending.
Display buildDisplay(const Scene& scene, const ShownPaths& shown, const std::optional<Correction>& correction,
                     const DisplaySettings& settings, const std::optional<Correction>& preview = std::nullopt);

/// The static scene: a DELETEALL, then one shape per scene object coloured by attribute (namespace "objects"),
/// labels ("labels") and the held object translucent at its goal ("goal"). An object whose id is another object's id,
/// '_' and more, of the same type and touching it (laptop_screen, shopping_bag_wall_near) is a part of that object
/// and gets no label of its own.
visualization_msgs::MarkerArray sceneMarkers(const Scene& scene, const DisplaySettings& settings);

/// The held object at `object_pose` (namespace "held_object"), for the animation.
visualization_msgs::Marker heldObjectMarker(const Scene& scene, const Eigen::Isometry3d& object_pose);

/// A visualization_msgs::Marker of the given shape (CUBE, CYLINDER or SPHERE with matching scale).
visualization_msgs::Marker shapeMarker(const Shape& shape, const Eigen::Isometry3d& pose, const Rgba& color);

}  // namespace markers
}  // namespace coactive
