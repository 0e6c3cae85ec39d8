// Marker construction: path colours and names per rank, menus, waypoint markers, the correction overlay, the scene.
#include <gtest/gtest.h>

#include <algorithm>

#include "coactive_core/testing.h"
#include "coactive_markers/display.h"

namespace coactive {
namespace markers {
namespace {

using testing::makeScene;
using testing::makeTrajectory;
using visualization_msgs::InteractiveMarker;
using visualization_msgs::InteractiveMarkerControl;
using visualization_msgs::Marker;

const InteractiveMarker* find(const Display& display, const std::string& name) {
  for (const auto& m : display.markers) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::vector<std::uint32_t> menuIds(const InteractiveMarker& m) {
  std::vector<std::uint32_t> ids;
  for (const auto& e : m.menu_entries) ids.push_back(e.id);
  return ids;
}

bool saturatedPrimary(const Rgba& c) {
  const float channels[] = {c.r, c.g, c.b};
  for (int i = 0; i < 3; ++i) {
    bool others_dark = true;
    for (int j = 0; j < 3; ++j) {
      if (j != i && channels[j] > 0.3f) others_dark = false;
    }
    if (channels[i] > 0.7f && others_dark) return true;
  }
  return false;
}

class DisplayTest : public ::testing::Test {
 protected:
  Scene scene_ = makeScene();
  Trajectory a_ = makeTrajectory("a", 30, 0.1);
  Trajectory b_ = makeTrajectory("b", 30, 0.3);
  Trajectory c_ = makeTrajectory("c", 30, 0.5);
  DisplaySettings settings_;
};

TEST_F(DisplayTest, TopThreeAreRedGreenBluePathsOfTheHeldObject) {
  const Display display = buildDisplay(scene_, {&a_, &b_, &c_}, std::nullopt, settings_);
  const Rgba expected[] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
  const Trajectory* trajectories[] = {&a_, &b_, &c_};
  for (int rank = 1; rank <= 3; ++rank) {
    const InteractiveMarker* m = find(display, pathMarkerName(rank));
    ASSERT_NE(m, nullptr) << rank;
    EXPECT_EQ(m->header.frame_id, "base");
    ASSERT_EQ(m->controls.size(), 1u);
    EXPECT_EQ(m->controls[0].interaction_mode, InteractiveMarkerControl::MENU);
    const Marker& line = m->controls[0].markers.at(0);
    EXPECT_EQ(line.type, Marker::LINE_STRIP);
    EXPECT_FLOAT_EQ(line.color.r, expected[rank - 1].r);
    EXPECT_FLOAT_EQ(line.color.g, expected[rank - 1].g);
    EXPECT_FLOAT_EQ(line.color.b, expected[rank - 1].b);
    ASSERT_EQ(line.points.size(), 30u);
    const Eigen::Vector3d mid = trajectories[rank - 1]->waypoints[15].object.translation();
    EXPECT_DOUBLE_EQ(line.points[15].z, mid.z());
    EXPECT_EQ(display.registry.at(m->name).rank, rank);
  }
}

TEST_F(DisplayTest, OnlyLowerRanksOfferPrefer) {
  const Display display = buildDisplay(scene_, {&a_, &b_, &c_}, std::nullopt, settings_);
  EXPECT_EQ(menuIds(*find(display, "path_rank_1")), (std::vector<std::uint32_t>{kNextTaskEntry}));
  EXPECT_EQ(menuIds(*find(display, "path_rank_2")), (std::vector<std::uint32_t>{kPreferEntry, kNextTaskEntry}));
  EXPECT_EQ(find(display, "path_rank_3")->menu_entries.at(0).title, "prefer this trajectory");
}

TEST_F(DisplayTest, ALaterPageIsLabelledWithItsRanksAndOffersShowOtherPaths) {
  const Display display = buildDisplay(scene_, ShownPaths({&a_, &b_, &c_}, {1, 4, 5}, true), std::nullopt, settings_);
  EXPECT_EQ(find(display, "path_rank_2")->description, "4: " + b_.id);
  EXPECT_EQ(find(display, "path_rank_3")->description, "5: " + c_.id);
  EXPECT_EQ(menuIds(*find(display, "path_rank_1")), (std::vector<std::uint32_t>{kShowOthersEntry, kNextTaskEntry}));
  EXPECT_EQ(menuIds(*find(display, "path_rank_2")),
            (std::vector<std::uint32_t>{kPreferEntry, kShowOthersEntry, kNextTaskEntry}));
  EXPECT_EQ(menuIds(*find(display, kTaskMenuMarker)), (std::vector<std::uint32_t>{kNextTaskEntry, kShowOthersEntry}));
  EXPECT_EQ(find(display, "path_rank_1")->menu_entries.at(0).title, "show other paths");
  // The last page: nothing further to show, no entry.
  const Display last = buildDisplay(scene_, ShownPaths({&a_, &b_}, {1, 6}, false), std::nullopt, settings_);
  EXPECT_EQ(menuIds(*find(last, "path_rank_1")), (std::vector<std::uint32_t>{kNextTaskEntry}));
}

TEST_F(DisplayTest, RobotMenuOffersExecuteOnTheTopAndTheTaskMenu) {
  settings_.robot_menu = true;
  const Display display = buildDisplay(scene_, {&a_, &b_, &c_}, std::nullopt, settings_);
  EXPECT_EQ(menuIds(*find(display, "path_rank_1")), (std::vector<std::uint32_t>{kNextTaskEntry, kExecuteEntry}));
  EXPECT_EQ(menuIds(*find(display, "path_rank_2")), (std::vector<std::uint32_t>{kPreferEntry, kNextTaskEntry}));
  EXPECT_EQ(menuIds(*find(display, kTaskMenuMarker)), (std::vector<std::uint32_t>{kNextTaskEntry, kExecuteEntry}));
  EXPECT_EQ(find(display, "path_rank_1")->menu_entries.back().title, "execute on robot");
}

TEST_F(DisplayTest, FewerCandidatesFewerPaths) {
  const Display display = buildDisplay(scene_, {&a_, &b_}, std::nullopt, settings_);
  EXPECT_NE(find(display, "path_rank_2"), nullptr);
  EXPECT_EQ(find(display, "path_rank_3"), nullptr);
  EXPECT_EQ(display.registry.count("path_rank_3"), 0u);
  EXPECT_TRUE(buildDisplay(scene_, {}, std::nullopt, settings_).markers.empty());
}

TEST_F(DisplayTest, RegistryDescribesExactlyTheMarkers) {
  Correction correction{b_, {10}};
  const Display display = buildDisplay(scene_, {&a_, &b_, &c_}, correction, settings_);
  ASSERT_EQ(display.registry.size(), display.markers.size());
  for (const auto& m : display.markers) {
    ASSERT_EQ(display.registry.count(m.name), 1u) << m.name;
    EXPECT_EQ(menuIds(m), display.registry.at(m.name).menu) << m.name;
  }
}

TEST_F(DisplayTest, SixDofMarkersOnInteriorWaypointsOfTheTop) {
  EXPECT_EQ(waypointMarkerIndices(30, 5), (std::vector<std::size_t>{5, 10, 15, 20, 25}));
  EXPECT_EQ(waypointMarkerIndices(3, 5), (std::vector<std::size_t>{}));
  EXPECT_EQ(waypointMarkerIndices(4, 1), (std::vector<std::size_t>{1, 2}));
  const Display display = buildDisplay(scene_, {&a_, &b_, &c_}, std::nullopt, settings_);
  const InteractiveMarker* m = find(display, "waypoint_10");
  ASSERT_NE(m, nullptr);
  EXPECT_DOUBLE_EQ(m->pose.position.y, a_.waypoints[10].object.translation().y());
  int move = 0, rotate = 0;
  for (const auto& c : m->controls) {
    move += c.interaction_mode == InteractiveMarkerControl::MOVE_AXIS;
    rotate += c.interaction_mode == InteractiveMarkerControl::ROTATE_AXIS;
    const double n = c.orientation.w * c.orientation.w + c.orientation.x * c.orientation.x +
                     c.orientation.y * c.orientation.y + c.orientation.z * c.orientation.z;
    EXPECT_NEAR(n, 1.0, 1e-12);
  }
  EXPECT_EQ(move, 3);
  EXPECT_EQ(rotate, 3);
  EXPECT_TRUE(display.registry.at("waypoint_10").movable);
  EXPECT_EQ(display.registry.at("waypoint_10").waypoint, 10u);
  EXPECT_EQ(menuIds(*m), (std::vector<std::uint32_t>{kNextTaskEntry}));
  EXPECT_EQ(find(display, kCorrectedPathMarker), nullptr);
}

TEST_F(DisplayTest, CorrectionShowsOldWaypointRedNewGreenAndOffersSubmit) {
  Trajectory corrected = a_;
  corrected.waypoints[10].object.translation() += Eigen::Vector3d(0.0, 0.0, 0.2);
  const Display display = buildDisplay(scene_, {&a_, &b_, &c_}, Correction{corrected, {10}}, settings_);
  const InteractiveMarker* path = find(display, kCorrectedPathMarker);
  ASSERT_NE(path, nullptr);
  const auto& visuals = path->controls.at(0).markers;
  ASSERT_EQ(visuals.size(), 3u);
  EXPECT_EQ(visuals[1].type, Marker::SPHERE);
  EXPECT_FLOAT_EQ(visuals[1].color.r, 1.f);
  EXPECT_FLOAT_EQ(visuals[1].color.g, 0.f);
  EXPECT_DOUBLE_EQ(visuals[1].pose.position.z, a_.waypoints[10].object.translation().z());
  EXPECT_FLOAT_EQ(visuals[2].color.g, 1.f);
  EXPECT_FLOAT_EQ(visuals[2].color.r, 0.f);
  EXPECT_DOUBLE_EQ(visuals[2].pose.position.z, corrected.waypoints[10].object.translation().z());
  EXPECT_EQ(menuIds(*path), (std::vector<std::uint32_t>{kSubmitCorrectionEntry, kDiscardCorrectionEntry}));
  // The waypoint marker follows the correction, so further drags refine it.
  EXPECT_DOUBLE_EQ(find(display, "waypoint_10")->pose.position.z, corrected.waypoints[10].object.translation().z());
  const auto& wp_menu = display.registry.at("waypoint_10").menu;
  EXPECT_NE(std::find(wp_menu.begin(), wp_menu.end(), kSubmitCorrectionEntry), wp_menu.end());
}

TEST(Colors, SceneColoursNeverLookLikeAPath) {
  for (int rank = 1; rank <= 3; ++rank) EXPECT_TRUE(saturatedPrimary(rankColor(rank)));
  for (int a = 0; a < kNumAttributes; ++a)
    EXPECT_FALSE(saturatedPrimary(attributeColor(static_cast<Attribute>(a)))) << a;
  EXPECT_FALSE(saturatedPrimary(kTableColor));
  EXPECT_FALSE(saturatedPrimary(kPlainColor));
  EXPECT_FALSE(saturatedPrimary(kCorrectedPathColor));
}

TEST(Colors, MostSafetyRelevantAttributeWins) {
  AttributeSet set;
  set.set(static_cast<int>(Attribute::kElectronic));
  set.set(static_cast<int>(Attribute::kLiquid));
  const Rgba liquid = attributeColor(Attribute::kLiquid);
  EXPECT_FLOAT_EQ(attributeSetColor(set).b, liquid.b);
  EXPECT_FLOAT_EQ(attributeSetColor(set).g, liquid.g);
  SceneObject glass_table;
  glass_table.is_table = true;
  glass_table.attributes.set(static_cast<int>(Attribute::kFragile));
  EXPECT_FLOAT_EQ(objectColor(glass_table).r, attributeColor(Attribute::kFragile).r);
  SceneObject plain_table;
  plain_table.is_table = true;
  EXPECT_FLOAT_EQ(objectColor(plain_table).r, kTableColor.r);
}

TEST(SceneMarkers, PartsOfAnObjectAreDrawnWithoutLabelsOfTheirOwn) {
  Scene scene = makeScene();
  ASSERT_GE(scene.objects.size(), 2u);
  SceneObject wall = scene.objects[1];
  wall.id = scene.objects[1].id + "_wall_near";
  SceneObject namesake = scene.objects[1];
  namesake.id = scene.objects[1].id + "x";  // shares the prefix without the '_': an object of its own
  SceneObject apart = scene.objects[1];     // the id of a part, but it stands elsewhere (a second diner)
  apart.id = scene.objects[1].id + "_end";
  apart.pose.translation().x() += 5.0;
  SceneObject other_kind = scene.objects[1];  // the id of a part, another type (the desk's desk_lamp)
  other_kind.id = scene.objects[1].id + "_lamp";
  other_kind.type = scene.objects[1].type + "_lamp";
  for (const SceneObject& o : {wall, namesake, apart, other_kind}) scene.objects.push_back(o);
  const visualization_msgs::MarkerArray array = sceneMarkers(scene, DisplaySettings{});
  std::vector<std::string> labels;
  int shapes = 0;
  for (const auto& m : array.markers) {
    if (m.ns == "labels") labels.push_back(m.text.substr(0, m.text.find(' ')));
    if (m.ns == "objects") ++shapes;
  }
  EXPECT_EQ(shapes, static_cast<int>(scene.objects.size()));  // every part is drawn
  EXPECT_EQ(labels.size(), scene.objects.size() - 1);
  EXPECT_EQ(std::count(labels.begin(), labels.end(), wall.id), 0);
  for (const SceneObject* own : {&namesake, &apart, &other_kind}) {
    EXPECT_EQ(std::count(labels.begin(), labels.end(), own->id), 1) << own->id;
  }
  EXPECT_EQ(std::count(labels.begin(), labels.end(), scene.objects[1].id), 1);
}

TEST(SceneMarkers, ShapesSizedAndColouredByAttribute) {
  const Scene scene = makeScene();
  const visualization_msgs::MarkerArray array = sceneMarkers(scene, DisplaySettings{});
  ASSERT_FALSE(array.markers.empty());
  EXPECT_EQ(array.markers.front().action, Marker::DELETEALL);
  std::vector<const Marker*> objects;
  for (const auto& m : array.markers) {
    if (m.ns == "objects") objects.push_back(&m);
  }
  ASSERT_EQ(objects.size(), 3u);
  EXPECT_EQ(objects[0]->type, Marker::CUBE);
  EXPECT_DOUBLE_EQ(objects[0]->scale.y, 2.0);
  EXPECT_EQ(objects[2]->type, Marker::CYLINDER);
  EXPECT_DOUBLE_EQ(objects[2]->scale.x, 0.4);
  EXPECT_DOUBLE_EQ(objects[2]->scale.z, 1.7);
  EXPECT_FLOAT_EQ(objects[1]->color.r, attributeColor(Attribute::kElectronic).r);
  EXPECT_FLOAT_EQ(objects[2]->color.r, attributeColor(Attribute::kHuman).r);
  EXPECT_LT(objects[2]->color.a, 0.5f);  // people are see-through: they must not hide the scene behind them
  EXPECT_FLOAT_EQ(objects[0]->color.a, 1.f);
  const Marker& goal = array.markers.back();
  EXPECT_EQ(goal.ns, "goal");
  EXPECT_DOUBLE_EQ(goal.pose.position.x, 0.7);
  EXPECT_LT(goal.color.a, 1.f);
}

}  // namespace
}  // namespace markers
}  // namespace coactive
