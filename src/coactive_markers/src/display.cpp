#include "coactive_markers/display.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace coactive {
namespace markers {
namespace {

using visualization_msgs::InteractiveMarker;
using visualization_msgs::InteractiveMarkerControl;
using visualization_msgs::Marker;

geometry_msgs::Pose poseMsg(const Eigen::Isometry3d& pose) {
  geometry_msgs::Pose msg;
  const Eigen::Quaterniond q(pose.rotation());
  msg.position.x = pose.translation().x();
  msg.position.y = pose.translation().y();
  msg.position.z = pose.translation().z();
  msg.orientation.x = q.x();
  msg.orientation.y = q.y();
  msg.orientation.z = q.z();
  msg.orientation.w = q.w();
  return msg;
}

geometry_msgs::Point pointMsg(const Eigen::Vector3d& p) {
  geometry_msgs::Point msg;
  msg.x = p.x();
  msg.y = p.y();
  msg.z = p.z();
  return msg;
}

std_msgs::ColorRGBA colorMsg(const Rgba& c) {
  std_msgs::ColorRGBA msg;
  msg.r = c.r;
  msg.g = c.g;
  msg.b = c.b;
  msg.a = c.a;
  return msg;
}

geometry_msgs::Quaternion quaternion(double w, double x, double y, double z) {
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  geometry_msgs::Quaternion q;
  q.w = w / n;
  q.x = x / n;
  q.y = y / n;
  q.z = z / n;
  return q;
}

Marker pathLine(const Trajectory& trajectory, const Rgba& color, double width) {
  Marker line;
  line.type = Marker::LINE_STRIP;
  line.pose.orientation.w = 1.0;
  line.scale.x = width;
  line.color = colorMsg(color);
  for (const Waypoint& w : trajectory.waypoints) line.points.push_back(pointMsg(w.object.translation()));
  return line;
}

Marker waypointDots(const Trajectory& trajectory, const Rgba& color, double size) {
  Marker dots;
  dots.type = Marker::SPHERE_LIST;
  dots.pose.orientation.w = 1.0;
  dots.scale.x = dots.scale.y = dots.scale.z = size;
  dots.color = colorMsg(color);
  for (const Waypoint& w : trajectory.waypoints) dots.points.push_back(pointMsg(w.object.translation()));
  return dots;
}

Marker sphere(const Eigen::Vector3d& at, double diameter, const Rgba& color) {
  Marker m;
  m.type = Marker::SPHERE;
  m.pose.position = pointMsg(at);
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = diameter;
  m.color = colorMsg(color);
  return m;
}

void addMenu(InteractiveMarker* marker, MarkerInfo* info, const std::vector<std::uint32_t>& entries) {
  for (std::uint32_t id : entries) {
    visualization_msgs::MenuEntry entry;
    entry.id = id;
    entry.parent_id = 0;
    entry.title = menuEntryTitle(id);
    entry.command_type = visualization_msgs::MenuEntry::FEEDBACK;
    marker->menu_entries.push_back(entry);
  }
  info->menu = entries;
}

InteractiveMarker baseMarker(const Scene& scene, const std::string& name, const std::string& description) {
  InteractiveMarker marker;
  marker.header.frame_id = scene.frame_id;
  marker.name = name;
  marker.description = description;
  marker.pose.orientation.w = 1.0;
  marker.scale = 1.0;
  return marker;
}

InteractiveMarkerControl menuControl(std::vector<Marker> visuals) {
  InteractiveMarkerControl control;
  control.name = "menu";
  control.orientation.w = 1.0;
  control.interaction_mode = InteractiveMarkerControl::MENU;
  control.always_visible = true;
  control.markers = std::move(visuals);
  return control;
}

void addSixDofControls(InteractiveMarker* marker) {
  struct Axis {
    const char* name;
    double w, x, y, z;
  };
  // Axis orientations as in the interactive_markers tutorials: (1,1,0,0) is x, (1,0,1,0) is z, (1,0,0,1) is y.
  const Axis axes[] = {{"x", 1, 1, 0, 0}, {"z", 1, 0, 1, 0}, {"y", 1, 0, 0, 1}};
  for (const Axis& axis : axes) {
    for (const bool rotate : {false, true}) {
      InteractiveMarkerControl control;
      control.name = std::string(rotate ? "rotate_" : "move_") + axis.name;
      control.orientation = quaternion(axis.w, axis.x, axis.y, axis.z);
      control.orientation_mode = InteractiveMarkerControl::FIXED;
      control.interaction_mode = rotate ? InteractiveMarkerControl::ROTATE_AXIS : InteractiveMarkerControl::MOVE_AXIS;
      marker->controls.push_back(control);
    }
  }
}

}  // namespace

const char* menuEntryTitle(std::uint32_t id) {
  switch (id) {
    case kPreferEntry:
      return "prefer this trajectory";
    case kNextTaskEntry:
      return "next task";
    case kSubmitCorrectionEntry:
      return "submit correction";
    case kDiscardCorrectionEntry:
      return "discard correction";
    case kExecuteEntry:
      return "execute on robot";
    case kShowOthersEntry:
      return "show other paths";
    default:
      return "?";
  }
}

std::string pathMarkerName(int rank) { return "path_rank_" + std::to_string(rank); }

std::string waypointMarkerName(std::size_t waypoint) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "waypoint_%02zu", waypoint);
  return buffer;
}

std::vector<std::size_t> waypointMarkerIndices(std::size_t num_waypoints, int stride) {
  std::vector<std::size_t> indices;
  const std::size_t step = static_cast<std::size_t>(std::max(1, stride));
  for (std::size_t j = step; j + 1 < num_waypoints; j += step) indices.push_back(j);
  return indices;
}

namespace {

/// A corrected path (the pending correction or the live preview) with its moved waypoints old and new.
InteractiveMarker correctionMarker(const Scene& scene, const Trajectory& shown, const Correction& correction,
                                   const std::string& name, const std::string& description, const Rgba& color,
                                   const DisplaySettings& settings) {
  InteractiveMarker marker = baseMarker(scene, name, description);
  std::vector<Marker> visuals = {pathLine(correction.corrected, color, settings.path_width)};
  for (std::size_t j : correction.moved) {
    if (j >= shown.size() || j >= correction.corrected.size()) continue;
    visuals.push_back(sphere(shown.waypoints[j].object.translation(), 4.0 * settings.path_width, kOldWaypointColor));
    visuals.push_back(
        sphere(correction.corrected.waypoints[j].object.translation(), 4.0 * settings.path_width, kNewWaypointColor));
  }
  marker.controls.push_back(menuControl(std::move(visuals)));
  return marker;
}

}  // namespace

Display buildDisplay(const Scene& scene, const ShownPaths& shown_paths, const std::optional<Correction>& correction,
                     const DisplaySettings& settings, const std::optional<Correction>& preview) {
  Display display;
  const std::vector<const Trajectory*>& top = shown_paths.paths;
  const std::size_t num_paths = std::min<std::size_t>(3, top.size());
  for (std::size_t i = 0; i < num_paths; ++i) {
    const int rank = static_cast<int>(i) + 1;  // the slot: path_rank_<rank>
    const std::size_t label = i < shown_paths.ranks.size() ? shown_paths.ranks[i] : i + 1;
    const Trajectory& trajectory = *top[i];
    InteractiveMarker marker = baseMarker(scene, pathMarkerName(rank), std::to_string(label) + ": " + trajectory.id);
    marker.controls.push_back(menuControl({pathLine(trajectory, rankColor(rank), settings.path_width),
                                           waypointDots(trajectory, rankColor(rank), 2.0 * settings.path_width)}));
    MarkerInfo info;
    info.kind = MarkerKind::kPath;
    info.rank = rank;
    std::vector<std::uint32_t> entries = {kNextTaskEntry};
    if (rank > 1) entries.insert(entries.begin(), kPreferEntry);
    if (shown_paths.other_paths) entries.insert(entries.end() - 1, kShowOthersEntry);
    if (rank == 1 && settings.robot_menu) entries.push_back(kExecuteEntry);
    addMenu(&marker, &info, entries);
    display.registry[marker.name] = info;
    display.markers.push_back(std::move(marker));
  }
  if (num_paths == 0) return display;

  const Trajectory& shown = *top[0];
  const Trajectory& editable = correction ? correction->corrected : shown;
  const std::vector<std::uint32_t> correction_menu =
      correction ? std::vector<std::uint32_t>{kSubmitCorrectionEntry, kDiscardCorrectionEntry, kNextTaskEntry}
                 : std::vector<std::uint32_t>{kNextTaskEntry};
  for (std::size_t j : waypointMarkerIndices(editable.size(), settings.waypoint_stride)) {
    InteractiveMarker marker = baseMarker(scene, waypointMarkerName(j), "");
    marker.pose = poseMsg(editable.waypoints[j].object);
    marker.scale = static_cast<float>(settings.waypoint_scale);
    InteractiveMarkerControl handle;
    handle.name = "drag";
    handle.orientation.w = 1.0;
    handle.interaction_mode = InteractiveMarkerControl::MOVE_ROTATE_3D;
    handle.always_visible = true;
    handle.markers.push_back(sphere(Eigen::Vector3d::Zero(), 0.35 * settings.waypoint_scale, {0.9f, 0.9f, 0.9f, 0.8f}));
    marker.controls.push_back(handle);
    addSixDofControls(&marker);
    MarkerInfo info;
    info.kind = MarkerKind::kWaypoint;
    info.waypoint = j;
    info.movable = true;
    addMenu(&marker, &info, correction_menu);
    display.registry[marker.name] = info;
    display.markers.push_back(std::move(marker));
  }

  if (correction) {
    InteractiveMarker marker =
        correctionMarker(scene, shown, *correction, kCorrectedPathMarker, "corrected", kCorrectedPathColor, settings);
    MarkerInfo info;
    info.kind = MarkerKind::kCorrectedPath;
    addMenu(&marker, &info, {kSubmitCorrectionEntry, kDiscardCorrectionEntry});
    display.registry[marker.name] = info;
    display.markers.push_back(std::move(marker));
  }
  if (preview) {
    InteractiveMarker marker = correctionMarker(scene, shown, *preview, kPreviewPathMarker, "preview while dragging",
                                                kPreviewPathColor, settings);
    MarkerInfo info;
    info.kind = MarkerKind::kPreviewPath;
    display.registry[marker.name] = info;
    display.markers.push_back(std::move(marker));
  }

  InteractiveMarker menu = baseMarker(scene, kTaskMenuMarker, "");
  menu.pose.position = pointMsg(scene.goal.translation() + Eigen::Vector3d(0.0, 0.0, 0.35));
  Marker label;
  label.type = Marker::TEXT_VIEW_FACING;
  label.pose.orientation.w = 1.0;
  label.scale.z = 0.05;
  label.color = colorMsg({1.f, 1.f, 1.f, 1.f});
  label.text = scene.id + (correction ? "  [correction pending]" : "");
  menu.controls.push_back(menuControl({label}));
  MarkerInfo info;
  info.kind = MarkerKind::kTaskMenu;
  std::vector<std::uint32_t> entries = {kNextTaskEntry};
  if (shown_paths.other_paths) entries.push_back(kShowOthersEntry);
  if (correction) entries.insert(entries.end(), {kSubmitCorrectionEntry, kDiscardCorrectionEntry});
  if (settings.robot_menu) entries.push_back(kExecuteEntry);
  addMenu(&menu, &info, entries);
  display.registry[menu.name] = info;
  display.markers.push_back(std::move(menu));
  return display;
}

Marker shapeMarker(const Shape& shape, const Eigen::Isometry3d& pose, const Rgba& color) {
  Marker m;
  m.pose = poseMsg(pose);
  m.color = colorMsg(color);
  switch (shape.type) {
    case Shape::Type::kBox:
      m.type = Marker::CUBE;
      m.scale.x = shape.dimensions.x();
      m.scale.y = shape.dimensions.y();
      m.scale.z = shape.dimensions.z();
      break;
    case Shape::Type::kCylinder:
      m.type = Marker::CYLINDER;
      m.scale.x = m.scale.y = 2.0 * shape.dimensions.x();
      m.scale.z = shape.dimensions.y();
      break;
    case Shape::Type::kSphere:
      m.type = Marker::SPHERE;
      m.scale.x = m.scale.y = m.scale.z = 2.0 * shape.dimensions.x();
      break;
  }
  return m;
}

namespace {

/// Whether `object` is drawn as a part of another scene object: its id is that object's id, '_' and more, it has
/// the same type, and their bounding boxes touch (laptop_screen of laptop, shopping_bag_wall_near of shopping_bag;
/// not desk_lamp of desk, nor diner_end, a second diner across the table).
bool isPartOfAnother(const Scene& scene, const SceneObject& object) {
  constexpr double kTouching = 0.01;  // m between the boxes
  for (const SceneObject& other : scene.objects) {
    const std::string& whole = other.id;
    if (whole.size() + 1 >= object.id.size() || object.id.compare(0, whole.size(), whole) != 0 ||
        object.id[whole.size()] != '_' || other.type != object.type) {
      continue;
    }
    const Eigen::Vector3d gap = (object.pose.translation() - other.pose.translation()).cwiseAbs() -
                                object.shape.worldHalfExtents(object.pose.rotation()) -
                                other.shape.worldHalfExtents(other.pose.rotation());
    if (gap.maxCoeff() <= kTouching) return true;
  }
  return false;
}

}  // namespace

visualization_msgs::MarkerArray sceneMarkers(const Scene& scene, const DisplaySettings& settings) {
  visualization_msgs::MarkerArray array;
  Marker clear;
  clear.header.frame_id = scene.frame_id;
  clear.action = Marker::DELETEALL;
  array.markers.push_back(clear);
  int id = 0;
  for (const SceneObject& object : scene.objects) {
    Marker m = shapeMarker(object.shape, object.pose, objectColor(object));
    m.header.frame_id = scene.frame_id;
    m.ns = "objects";
    m.id = id;
    array.markers.push_back(m);
    if (settings.show_labels && !isPartOfAnother(scene, object)) {
      Marker label;
      label.header.frame_id = scene.frame_id;
      label.ns = "labels";
      label.id = id;
      label.type = Marker::TEXT_VIEW_FACING;
      label.pose.orientation.w = 1.0;
      label.pose.position =
          pointMsg(object.pose.translation() +
                   Eigen::Vector3d(0, 0, object.shape.verticalHalfExtent(object.pose.rotation()) + 0.04));
      label.scale.z = 0.035;
      label.color = colorMsg({1.f, 1.f, 1.f, 0.9f});
      label.text = object.id;
      for (int a = 0; a < kNumAttributes; ++a) {
        if (object.attributes.test(a)) label.text += std::string(" ") + attributeName(static_cast<Attribute>(a));
      }
      array.markers.push_back(label);
    }
    ++id;
  }
  Rgba goal_color = attributeSetColor(scene.held.attributes);
  goal_color.a = static_cast<float>(settings.goal_alpha);
  Marker goal = shapeMarker(scene.held.shape, scene.goal, goal_color);
  goal.header.frame_id = scene.frame_id;
  goal.ns = "goal";
  goal.id = 0;
  array.markers.push_back(goal);
  return array;
}

Marker heldObjectMarker(const Scene& scene, const Eigen::Isometry3d& object_pose) {
  Marker m = shapeMarker(scene.held.shape, object_pose, attributeSetColor(scene.held.attributes));
  m.header.frame_id = scene.frame_id;
  m.ns = "held_object";
  m.id = 0;
  return m;
}

}  // namespace markers
}  // namespace coactive
