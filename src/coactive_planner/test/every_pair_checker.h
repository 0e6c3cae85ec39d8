#pragma once
// The straightforward reference collision check (test and benchmark use only, header-only): every enabled
// robot-environment, held-environment, self and held-arm pair of a task through fcl::collide, without a broad phase
// or bounds, meshes included. What CollisionWorld must answer (test_collision_world) and what it is timed against
// (bench_sampler).

#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "coactive_core/fcl_shapes.h"
#include "coactive_planner/collision_mesh.h"
#include "coactive_planner/collision_world.h"
#include "coactive_planner/robot_model.h"

namespace coactive {

class EveryPairChecker {
 public:
  EveryPairChecker(const RobotModel& model, const DisabledPairs& disabled, const Scene& scene, double margin)
      : model_(model) {
    for (const auto& g : model.movingGeometry()) {
      moving_.push_back(std::make_unique<fcl::CollisionObjectd>(g.mesh ? g.mesh->geometry : fclGeometry(g.shape)));
    }
    for (const auto& g : model.staticGeometry()) {
      environment_.push_back(
          std::make_unique<fcl::CollisionObjectd>(g.mesh ? g.mesh->geometry : fclGeometry(g.shape), g.origin));
    }
    for (const auto& object : scene.objects) {
      environment_.push_back(std::make_unique<fcl::CollisionObjectd>(fclGeometry(object.shape), object.pose));
    }
    // The same contact margin as CollisionWorld: sizes shrink by the margin on every face.
    Shape held = scene.held.shape;
    auto reduce = [](double size, double amount) { return std::max(size - amount, 0.5 * size); };
    if (held.type == Shape::Type::kBox) {
      for (int i = 0; i < 3; ++i) held.dimensions[i] = reduce(held.dimensions[i], 2.0 * margin);
    } else {
      held.dimensions.x() = reduce(held.dimensions.x(), margin);
      held.dimensions.y() = reduce(held.dimensions.y(), 2.0 * margin);
    }
    held_ = std::make_unique<fcl::CollisionObjectd>(fclGeometry(held));
    std::vector<Eigen::Isometry3d> frames;
    const Eigen::VectorXd zero = model.clampToLimits(Eigen::VectorXd::Zero(model.dof()));
    model.forwardKinematics(zero, &frames);
    held_origin_ = frames.back().inverse() * model.toolPose(zero) * scene.held.grasp;
    const int num_moving = static_cast<int>(moving_.size());
    const int num_static = static_cast<int>(model.staticGeometry().size());
    for (int a = 0; a < num_moving; ++a) {
      for (int b = a + 1; b < num_moving; ++b) {
        if (!disabled.movingPair(a, b)) self_pairs_.push_back({a, b});
      }
      for (int e = 0; e < static_cast<int>(environment_.size()); ++e) {
        if (e >= num_static || !disabled.staticPair(a, e)) environment_pairs_.push_back({a, e});
      }
      if (model.movingGeometryJoint()[a] != model.dof() - 1) held_pairs_.push_back(a);
    }
    request_.gjk_solver_type = fcl::GST_LIBCCD;
  }

  bool inCollision(const Eigen::VectorXd& q) {
    ++checks;
    model_.forwardKinematics(q, &frames_);
    for (std::size_t k = 0; k < moving_.size(); ++k) {
      moving_[k]->setTransform(frames_[model_.movingGeometryJoint()[k]] * model_.movingGeometry()[k].origin);
    }
    held_->setTransform(frames_.back() * held_origin_);
    auto collide = [&](const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
      fcl::CollisionResultd result;
      fcl::collide(&a, &b, request_, result);
      return result.isCollision();
    };
    for (const auto& pair : environment_pairs_) {
      if (collide(*moving_[pair.first], *environment_[pair.second])) return true;
    }
    for (const auto& object : environment_) {
      if (collide(*held_, *object)) return true;
    }
    for (const auto& pair : self_pairs_) {
      if (collide(*moving_[pair.first], *moving_[pair.second])) return true;
    }
    for (int k : held_pairs_) {
      if (collide(*held_, *moving_[k])) return true;
    }
    return false;
  }

  std::uint64_t checks = 0;

 private:
  const RobotModel& model_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> moving_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> environment_;
  std::unique_ptr<fcl::CollisionObjectd> held_;
  Eigen::Isometry3d held_origin_ = Eigen::Isometry3d::Identity();
  std::vector<std::pair<int, int>> self_pairs_;
  std::vector<std::pair<int, int>> environment_pairs_;
  std::vector<int> held_pairs_;
  fcl::CollisionRequestd request_;
  std::vector<Eigen::Isometry3d> frames_;
};

}  // namespace coactive
