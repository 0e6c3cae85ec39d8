#include "coactive_planner/collision_mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace coactive {
namespace {

Status meshError(const std::string& uri, const std::string& why) {
  return Status::error(StatusCode::kInvalidArgument, "collision mesh '" + uri + "': " + why);
}

/// ROS_PACKAGE_PATH entries that are, or contain, a folder named `package`.
std::string searchPackagePath(const std::string& package) {
  const char* env = std::getenv("ROS_PACKAGE_PATH");
  if (env == nullptr) return "";
  std::stringstream entries(env);
  std::string entry;
  std::error_code ec;
  while (std::getline(entries, entry, ':')) {
    if (entry.empty()) continue;
    const std::filesystem::path root(entry);
    if (root.filename() == package && std::filesystem::is_directory(root, ec)) return root.string();
    if (std::filesystem::is_directory(root / package, ec)) return (root / package).string();
  }
  return "";
}

void collectTriangles(const aiScene& scene, const aiNode& node, const aiMatrix4x4& transform,
                      const Eigen::Vector3d& scale, CollisionMesh* out) {
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int offset = static_cast<int>(out->vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out->vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation carry no surface
      out->triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                  offset + static_cast<int>(face.mIndices[1]),
                                  offset + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    const aiNode& child = *node.mChildren[c];
    collectTriangles(scene, child, transform * child.mTransformation, scale, out);
  }
}

}  // namespace

Result<std::string> resolveMeshUri(const std::string& uri, const PackagePathFn& package_path) {
  constexpr char kFile[] = "file://";
  constexpr char kPackage[] = "package://";
  if (uri.rfind(kFile, 0) == 0) {
    const std::string path = uri.substr(sizeof(kFile) - 1);
    if (path.empty() || path.front() != '/') return meshError(uri, "a file:// URI needs an absolute path");
    return path;
  }
  if (uri.rfind(kPackage, 0) == 0) {
    const std::string rest = uri.substr(sizeof(kPackage) - 1);
    const std::size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0) return meshError(uri, "expected package://<package>/<path>");
    const std::string package = rest.substr(0, slash);
    const std::string root = package_path ? package_path(package) : searchPackagePath(package);
    if (root.empty()) return meshError(uri, "package '" + package + "' is not found (is it on ROS_PACKAGE_PATH?)");
    return root + rest.substr(slash);
  }
  if (!uri.empty() && uri.front() == '/') return uri;
  return meshError(uri, "only file://, package:// and absolute paths are read (nothing is fetched from a network)");
}

Result<std::shared_ptr<const CollisionMesh>> makeCollisionMesh(std::string uri, std::vector<Eigen::Vector3d> vertices,
                                                               std::vector<Eigen::Vector3i> triangles) {
  if (vertices.empty() || triangles.empty()) return meshError(uri, "has no triangles");
  for (const Eigen::Vector3d& v : vertices) {
    if (!v.allFinite()) return meshError(uri, "has a NaN or infinite vertex");
  }
  const int n = static_cast<int>(vertices.size());
  for (const Eigen::Vector3i& t : triangles) {
    if ((t.array() < 0).any() || (t.array() >= n).any()) return meshError(uri, "has a vertex index out of range");
  }
  auto mesh = std::make_shared<CollisionMesh>();
  mesh->uri = std::move(uri);
  mesh->vertices = std::move(vertices);
  mesh->triangles = std::move(triangles);
  Eigen::Vector3d low = mesh->vertices.front(), high = low;
  for (const Eigen::Vector3d& v : mesh->vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  mesh->centre = 0.5 * (low + high);
  for (const Eigen::Vector3d& v : mesh->vertices) mesh->radius = std::max(mesh->radius, (v - mesh->centre).norm());

  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> faces;
  faces.reserve(mesh->triangles.size());
  for (const Eigen::Vector3i& t : mesh->triangles) faces.emplace_back(t.x(), t.y(), t.z());
  if (model->beginModel() != fcl::BVH_OK || model->addSubModel(mesh->vertices, faces) != fcl::BVH_OK ||
      model->endModel() != fcl::BVH_OK) {
    return meshError(mesh->uri, "FCL could not build its bounding volume hierarchy");
  }
  model->computeLocalAABB();
  mesh->geometry = std::move(model);
  return std::shared_ptr<const CollisionMesh>(std::move(mesh));
}

Result<std::shared_ptr<const CollisionMesh>> loadCollisionMesh(const std::string& uri, const Eigen::Vector3d& scale,
                                                               const PackagePathFn& package_path) {
  if (!scale.allFinite() || (scale.array() <= 0.0).any()) return meshError(uri, "scale must be finite and positive");
  Result<std::string> path = resolveMeshUri(uri, package_path);
  if (!path.ok()) return path.status();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path.value(), ec)) {
    return meshError(uri, "file '" + path.value() + "' does not exist");
  }
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path.value(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    return meshError(uri, std::string("cannot be read: ") + importer.GetErrorString());
  }
  CollisionMesh collected;
  // The root transform is assimp's up-axis conversion (see the header): left out.
  collectTriangles(*scene, *scene->mRootNode, aiMatrix4x4(), scale, &collected);
  return makeCollisionMesh(uri, std::move(collected.vertices), std::move(collected.triangles));
}

}  // namespace coactive
