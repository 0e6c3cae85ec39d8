#pragma once
// Collision meshes of URDF links (issue 14): loaded with assimp from file:// or package:// URIs, with the URDF
// scale, into one triangle soup per collision element, and an FCL geometry built once and shared.
//
// Representation: an FCL BVH model (OBBRSS) of the mesh's own triangles, not its convex hull. Real link meshes are
// concave (Baxter's pedestal has a cut-out base, a gripper's fingers a gap between them); a hull would fill those
// and refuse motions a person can see are free, and the planner only asks collide-or-not of the robot (no signed
// distance), which BVH models answer exactly. The cost is that a BVH is a surface: a scene object entirely inside a
// closed link mesh without touching its surface is not reported. Scene objects are larger than that in every task
// this stack plans, and the held object is checked against the arm's surfaces as before.
//
// Units and axes: vertices are in the collision element's frame, multiplied by the URDF <mesh scale>; the root
// node transform assimp applies for files declaring another up axis (Collada's Y_UP) is ignored, so meshes keep the
// ROS convention (z up, as MoveIt's geometric_shapes does); the transforms of the file's other nodes are applied.
// ROS-free: package:// URIs are resolved by the caller's PackagePathFn (planner_node passes ros::package).
// Thread safety: a loaded CollisionMesh is immutable; its FCL geometry may be used by several threads at once
// (collision queries only read it).

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "coactive_core/status.h"

namespace fcl {
template <typename S>
class CollisionGeometry;
}  // namespace fcl

namespace coactive {

struct CollisionMesh {
  std::string uri;  ///< as written in the URDF
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  /// A sphere around every vertex: the collision world's cheap culling bound.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
  std::shared_ptr<fcl::CollisionGeometry<double>> geometry;  ///< the BVH model (built by loadCollisionMesh)
};

/// Directory of a ROS package by name, or "" when unknown.
using PackagePathFn = std::function<std::string(const std::string& package)>;

/// The file a mesh URI names: "file:///abs/path", "/abs/path" or "package://pkg/rel/path" (through `package_path`;
/// without one, the ROS_PACKAGE_PATH directories are searched for a folder named pkg). kInvalidArgument naming the
/// URI when it cannot be resolved (an unknown package, a relative path, another scheme such as http://: nothing is
/// ever fetched from the network).
Result<std::string> resolveMeshUri(const std::string& uri, const PackagePathFn& package_path = nullptr);

/// Loads every triangle of the file `uri` resolves to, scaled per axis by `scale`, and builds its BVH model.
/// kInvalidArgument naming the URI (and assimp's reason) when the file is missing, cannot be parsed, or has no
/// triangles, or when a scale entry is not finite and positive.
Result<std::shared_ptr<const CollisionMesh>> loadCollisionMesh(const std::string& uri, const Eigen::Vector3d& scale,
                                                               const PackagePathFn& package_path = nullptr);

/// The same for vertices and triangles already in memory (tests, generated geometry); kInvalidArgument for an
/// empty mesh, a non-finite vertex or an index out of range.
Result<std::shared_ptr<const CollisionMesh>> makeCollisionMesh(std::string uri, std::vector<Eigen::Vector3d> vertices,
                                                               std::vector<Eigen::Vector3i> triangles);

}  // namespace coactive
