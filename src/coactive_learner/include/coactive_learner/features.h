#pragma once
// Trajectory features phi(x, y) = [phi_O, phi_E] of SPEC section 4, from a Scene and an annotated Trajectory only
// (object poses and shoulder/elbow/wrist positions per waypoint; no robot model). Index map: feature_layout.h.
//
// Readings and definitions (where SPEC leaves room):
//  - Resampling: every trajectory is resampled to N waypoints (FeatureSettings::num_waypoints, default 30)
//    uniformly in time when its waypoint times strictly increase, else uniformly in waypoint index; positions are
//    interpolated linearly, orientations by slerp. A trajectory already at N uniformly timed waypoints is used as
//    is. The thirds are waypoints [0, N/3), [N/3, 2N/3), [2N/3, N).
//  - The held object's "vertical axis" is its local z axis (a cylinder's axis); its deviation at waypoint j is the
//    angle between that axis and the same axis at the scene's goal pose.
//  - Distances are between the held object's shape at the waypoint's object pose and each scene object's shape
//    (distance.h: exact closed forms, FCL's GJK for the rest), 0 when they touch or overlap; d is the vector from
//    the held object's closest point to the scene object's. Pairs that a lower bound (bounding spheres, then the
//    enclosing vertical prisms) proves too far to change any feature are skipped.
//  - phi_O edge features per (waypoint j, object k) on an edge: max(0, tau - |d_a|) / tau for a = x, y, z and 1
//    for "below". On an edge that exists only because o_k is below (distance >= tau), the x and y proximities are
//    still computed from d and are 1 when o_k is straight below (d is then vertical).
//  - "o_k lies below the held object": the vertical line through the held object's centre meets o_k, and the
//    highest such point is at or below the held object's lowest point (+1e-6 m).
//  - Vertical distance (to the nearest surface below): the held object's lowest z minus the highest of those
//    points over all objects below it (tables included); none below gives the cap.
//  - Horizontal distance (to surrounding objects): the minimum distance to the non-table objects whose vertical
//    extent overlaps the held object's (the objects beside it; for upright shapes this is exactly the distance
//    between their horizontal footprints); none gives the cap.
//  - Table distance: minimum distance to the objects flagged is_table; goal distance: from the held object's
//    centre to the goal position.
//  - phi_robot: wrist and elbow minus shoulder in cylindrical coordinates about the scene frame's vertical through
//    the shoulder: r = |(dx, dy)|, theta = atan2(dy, dx) in (-pi, pi], z = dz. Ties take the first waypoint.
//  - Spectra and the spectrogram (3 windows = the thirds, 2 bands): spectrum.h.
//  - An object's attributes are its attribute set, plus `human` when is_human is set. Tables take part in phi_O
//    like any object (a glass table is fragile) and in "below", but not in the horizontal distance.
//
// Scaling to order 1 (fixed constants below). Typical values lie within [-1, 1] or [0, a few]. Band powers are
// quadratic in amplitude and so heavy-tailed; their scales were raised tenfold after the first evaluation, where
// they reached 30-60 (sd ~2) and dominated the perceptron's steps (results/eval/analysis.md). Over the evaluation's
// 3380 candidates every band-power feature now has its 99th percentile at or below 1.6 and its maximum below 10
// (the vertical-distance spectrogram, taken of the capped distance in m, is largest where the surface below jumps,
// e.g. over a table's edge):
//  | feature                                   | raw                | stored                               |
//  |-------------------------------------------|--------------------|--------------------------------------|
//  | phi_O proximity x/y/z                     | |d_a| in m          | max(0, tau - |d_a|) / tau, summed/N  |
//  | phi_O below                               | 0 or 1             | summed over edges / N                |
//  | phi_robot r, z                            | m                  | / kArmLengthScale                    |
//  | phi_robot theta                           | rad                | / kAngleScale                        |
//  | phi_obj cosines                           | [-1, 1]            | as is                                |
//  | phi_obj x/y/z band power, low / high      | m^2                | / kPositionPowerScaleLow / ...High   |
//  | phi_obj deviation-angle power, low / high | rad^2              | / kAnglePowerScaleLow / ...High      |
//  | spectrogram of vertical distance, l / h   | m^2                | / kVerticalPowerScaleLow / ...High   |
//  | vertical / horizontal / table / goal dist | m                  | min(d, cap) / cap with the caps below |

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "coactive_core/scene.h"
#include "coactive_core/status.h"
#include "coactive_core/trajectory.h"
#include "coactive_learner/distance.h"
#include "coactive_learner/feature_layout.h"
#include "coactive_learner/spectrum.h"

namespace coactive {

constexpr double kArmLengthScale = 1.0;           ///< m
constexpr double kAngleScale = 3.14159265358979;  ///< rad
// Band powers fall off with frequency on smooth paths, so each band has its own scale; a sinusoid of amplitude A
// in one bin adds A^2 / 2 / (bins in the band) before scaling.
constexpr double kPositionPowerScaleLow = 1e-2;   ///< m^2, phi_obj x/y/z low band
constexpr double kPositionPowerScaleHigh = 1e-3;  ///< m^2, phi_obj x/y/z high band
constexpr double kAnglePowerScaleLow = 1e-1;      ///< rad^2, phi_obj deviation angle low band
constexpr double kAnglePowerScaleHigh = 1e-2;     ///< rad^2, phi_obj deviation angle high band
/// m^2, spectrogram of the vertical distance, low and high band. Larger than for positions: the distance jumps
/// where the surface below changes (an object's top edge, the table's edge), which the position signals never do.
constexpr double kVerticalPowerScaleLow = 1e-1;
constexpr double kVerticalPowerScaleHigh = 1e-2;
constexpr double kVerticalDistanceCap = 1.0;    ///< m
constexpr double kHorizontalDistanceCap = 0.5;  ///< m
constexpr double kTableDistanceCap = 1.0;       ///< m
constexpr double kGoalDistanceCap = 1.5;        ///< m
constexpr double kBelowTolerance = 1e-6;        ///< m

/// Row-major so that each candidate's feature vector is contiguous.
using FeatureMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct FeatureSettings {
  FeatureGroupMask groups;  ///< switched-off groups are left at zero (for ablations)
  double tau = 0.3;         ///< m: phi_O joins a waypoint and an object closer than this (DECIDED)
  int num_waypoints = 30;   ///< N: trajectories are resampled to N waypoints; a multiple of 3, at least 6
  /// The straightforward reference implementation, for tests and benchmarks: FCL for every (waypoint, object)
  /// pair with no culling and no closed forms, and a naive DFT. Same features up to FCL's accuracy.
  bool reference = false;

  /// kInvalidArgument naming the field unless tau is finite and positive and num_waypoints is valid.
  Status validate() const;
};

/// Scene-level data shared by every trajectory of a candidate set: placed shapes, attributes, goal.
/// Immutable once made; safe to share between threads.
class PreparedScene {
 public:
  /// kNonFinite / kInvalidShape naming the object when a pose or a shape is unusable.
  static Result<std::shared_ptr<const PreparedScene>> make(const Scene& scene);

  const std::string& sceneId() const { return scene_id_; }

 private:
  friend class FeatureExtractor;
  struct Object {
    PlacedShape placed;
    AttributeSet attributes;
    bool table = false;
  };
  std::string scene_id_;
  std::vector<Object> objects_;
  PlacedShape held_;
  AttributeSet held_attributes_;
  Eigen::Vector3d goal_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_axis_ = Eigen::Vector3d::UnitZ();
};

/// Computes phi for trajectories. Holds scratch buffers and FFT plans: not thread-safe, use one per thread.
class FeatureExtractor {
 public:
  /// Throws std::invalid_argument with FeatureSettings::validate()'s message when the settings are invalid.
  explicit FeatureExtractor(const FeatureSettings& settings = FeatureSettings());

  const FeatureSettings& settings() const { return settings_; }

  /// Writes kFeatureDim values into `out`. kInvalidArgument for a trajectory without waypoints, kNonFinite
  /// naming the waypoint for NaN or infinite poses, positions or times. Any other input (2 waypoints, no
  /// motion, no objects) gives finite features.
  Status compute(const PreparedScene& scene, const Trajectory& trajectory, Eigen::Ref<Eigen::VectorXd> out);
  /// Convenience for one trajectory (prepares the scene each call).
  Result<Eigen::VectorXd> compute(const Scene& scene, const Trajectory& trajectory);
  /// One row per trajectory; the first failure is returned with the trajectory's index in the message.
  /// threads > 1 splits the trajectories into that many contiguous chunks, the first computed by this extractor
  /// and each other by a worker thread with its own extractor; the rows are the same as with one thread.
  Status computeAll(const PreparedScene& scene, const std::vector<Trajectory>& trajectories, FeatureMatrix* out,
                    int threads = 1);

 private:
  Status computeRange(const PreparedScene& scene, const std::vector<Trajectory>& trajectories, std::size_t begin,
                      std::size_t end, FeatureMatrix* out);
  void resample(const Trajectory& trajectory);
  void objectFeatures(const PreparedScene& scene, Eigen::Ref<Eigen::VectorXd> out);
  void robotFeatures(Eigen::Ref<Eigen::VectorXd> out) const;
  void heldObjectFeatures(const PreparedScene& scene, Eigen::Ref<Eigen::VectorXd> out);

  FeatureSettings settings_;
  SpectrumAnalyzer spectrum_;
  // Resampled trajectory, one entry per waypoint.
  std::vector<Eigen::Vector3d> position_;
  std::vector<Eigen::Matrix3d> rotation_;
  std::vector<Eigen::Vector3d> shoulder_, elbow_, wrist_;
  // Per-waypoint distances in m (before capping) and per-object edge sums.
  std::vector<double> vertical_, horizontal_, table_;
  std::vector<Eigen::Vector4d> edge_sums_;
  std::vector<Eigen::Vector3d> guesses_;  // GJK warm starts per object, carried from waypoint to waypoint
  std::vector<double> cosine_, angle_;    // of the deviation from the goal axis
};

}  // namespace coactive
