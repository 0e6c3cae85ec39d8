// Distance closed forms (spheres, vertical prisms, face gaps) against hand values and FCL; vertical line casts.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coactive_learner/distance.h"

namespace coactive {
namespace {

Eigen::Isometry3d at(double x, double y, double z, double yaw = 0.0) {
  return Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
}

TEST(Distance, UprightCylinderBesideBoxIsFootprintGap) {
  // Cup (r 0.04) centred 0.3 m from a 0.2 m box's centre along x, same height: gap 0.3 - 0.1 - 0.04 = 0.16.
  const PlacedShape cup = PlacedShape::place(Shape::cylinder(0.04, 0.1), at(0.3, 0, 0));
  const PlacedShape box = PlacedShape::place(Shape::box(0.2, 0.2, 0.2), at(0, 0, 0));
  ASSERT_TRUE(cup.vertical_prism);
  ASSERT_TRUE(box.vertical_prism);
  const auto d = closedFormDistance(cup, box);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->distance, 0.16, 1e-12);
  EXPECT_NEAR(d->vector.x(), -0.16, 1e-12) << "vector points from the held shape to the other";
  EXPECT_NEAR(d->vector.y(), 0.0, 1e-12);
  EXPECT_NEAR(d->vector.z(), 0.0, 1e-12);
}

TEST(Distance, PrismAboveAndBesideCombinesGaps) {
  // Box top at z = 0.1; cylinder bottom at 0.4 (gap 0.3), footprints 0.16 apart: distance hypot(0.16, 0.3).
  const PlacedShape cup = PlacedShape::place(Shape::cylinder(0.04, 0.1), at(0.3, 0, 0.45));
  const PlacedShape box = PlacedShape::place(Shape::box(0.2, 0.2, 0.2), at(0, 0, 0));
  const auto d = closedFormDistance(cup, box);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->distance, std::hypot(0.16, 0.3), 1e-12);
  EXPECT_NEAR(d->vector.z(), -0.3, 1e-12);
}

TEST(Distance, RotatedRectanglesUseVertexToEdge) {
  // A box turned 45 degrees about z: its corner points along +x at 0.1 * sqrt(2) from its centre.
  const PlacedShape a = PlacedShape::place(Shape::box(0.2, 0.2, 0.1), at(0, 0, 0, M_PI / 4));
  const PlacedShape b = PlacedShape::place(Shape::box(0.2, 0.2, 0.1), at(0.5, 0, 0));
  const auto d = closedFormDistance(a, b);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->distance, 0.5 - 0.1 - 0.1 * std::sqrt(2.0), 1e-12);
}

TEST(Distance, TiltedShapeAboveTableUsesFaceGap) {
  // A cylinder tilted 60 degrees over a wide box: the lowest point is inside the footprint, so the exact distance
  // is the vertical gap from that point to the top face.
  Eigen::Isometry3d pose = at(0, 0, 0.5);
  pose.rotate(Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitX()));
  const PlacedShape cup = PlacedShape::place(Shape::cylinder(0.04, 0.1), pose);
  const PlacedShape table = PlacedShape::place(Shape::box(1.0, 1.0, 0.05), at(0, 0, 0));
  ASSERT_FALSE(cup.vertical_prism);
  const auto d = closedFormDistance(cup, table);
  ASSERT_TRUE(d.has_value());
  const double lowest = 0.5 - (0.05 * std::cos(M_PI / 3) + 0.04 * std::sin(M_PI / 3));
  EXPECT_NEAR(d->distance, lowest - 0.025, 1e-12);
  EXPECT_NEAR(cup.z_min, lowest, 1e-12) << "z_min agrees with the support point";
}

TEST(Distance, SphereAgainstTiltedBox) {
  Eigen::Isometry3d pose = at(0, 0, 0);
  pose.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()));
  const PlacedShape box = PlacedShape::place(Shape::box(0.2, 0.2, 0.2), pose);
  const Eigen::Vector3d face_normal = pose.linear().col(0);
  const PlacedShape ball =
      PlacedShape::place(Shape::sphere(0.05), at(0, 0, 0) * Eigen::Translation3d(0.4 * face_normal));
  const auto d = closedFormDistance(ball, box);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->distance, 0.4 - 0.1 - 0.05, 1e-12);
}

TEST(Distance, OverlapIsZero) {
  const PlacedShape a = PlacedShape::place(Shape::cylinder(0.1, 0.2), at(0, 0, 0));
  const PlacedShape b = PlacedShape::place(Shape::box(0.2, 0.2, 0.2), at(0.15, 0, 0.05));
  const auto d = closedFormDistance(a, b);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->distance, 0.0);
  EXPECT_TRUE(d->vector.isZero());
}

TEST(Distance, ClosedFormsMatchFcl) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Shape shapes[] = {Shape::box(0.3, 0.1, 0.05), Shape::cylinder(0.05, 0.2), Shape::sphere(0.06),
                          Shape::box(0.1, 0.1, 0.4), Shape::cylinder(0.2, 0.05)};
  int closed = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Shape& sa = shapes[trial % 5];
    const Shape& sb = shapes[(trial / 5) % 5];
    Eigen::Isometry3d pa = at(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5, 6.0 * unit(rng));
    Eigen::Isometry3d pb = at(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5, 6.0 * unit(rng));
    if (trial % 3 == 0) pa.rotate(Eigen::AngleAxisd(2.0 * unit(rng), Eigen::Vector3d(unit(rng), 1, 0).normalized()));
    if (trial % 4 == 0) pb.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
    PlacedShape a = PlacedShape::place(sa, pa);
    PlacedShape b = PlacedShape::place(sb, pb);
    a.addGeometry();
    b.addGeometry();
    const auto exact = closedFormDistance(a, b);
    if (!exact) continue;
    ++closed;
    const ShapeDistance reference = fclDistance(a, b);
    EXPECT_NEAR(exact->distance, reference.distance, 2e-4) << "trial " << trial;
    if (reference.distance > 1e-3) {
      EXPECT_LT((exact->vector - reference.vector).norm(), 5e-3) << "trial " << trial;
    }
  }
  EXPECT_GT(closed, 300) << "most random pairs should have a closed form";
}

TEST(Distance, TopAlongVerticalLine) {
  const PlacedShape box = PlacedShape::place(Shape::box(0.4, 0.2, 0.1), at(1, 0, 0, 0.3));
  ASSERT_TRUE(box.topAlongVertical(1.05, 0.02).has_value());
  EXPECT_NEAR(*box.topAlongVertical(1.05, 0.02), 0.05, 1e-12);
  EXPECT_FALSE(box.topAlongVertical(1.0, 0.5).has_value());
  const PlacedShape ball = PlacedShape::place(Shape::sphere(0.1), at(0, 0, 1));
  EXPECT_NEAR(*ball.topAlongVertical(0.06, 0.0), 1.08, 1e-12);
  // A cylinder lying along x: the top along the line through its axis is at its radius.
  Eigen::Isometry3d lying = at(0, 0, 0);
  lying.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  const PlacedShape log = PlacedShape::place(Shape::cylinder(0.05, 0.5), lying);
  EXPECT_NEAR(*log.topAlongVertical(0.2, 0.03), std::sqrt(0.05 * 0.05 - 0.03 * 0.03), 1e-9);
  EXPECT_FALSE(log.topAlongVertical(0.3, 0.0).has_value()) << "beyond the end cap";
}

}  // namespace
}  // namespace coactive
