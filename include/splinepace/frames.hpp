// Orientation along a 3D path: at each point a right-handed orthonormal frame (tangent, up, side
// = tangent x up) that does not twist or flip.
//
//   rmf     the rotation-minimizing frame: `up` is carried along the path without turning about
//           the tangent, by double reflection (Wang, Jüttler, Zheng, Liu, "Computation of
//           rotation minimizing frames", ACM TOG 27(1), 2008; fourth order) on a grid of equal
//           parameter steps in every segment (so every knot is a grid point: Catmull–Rom and
//           Kochanek–Bartels curves are only C1 there). A segment's steps are doubled until its
//           transport agrees with the transport at half the steps to its share of the accuracy
//           (an estimate, not a proof). At a sample the frame is the transport from the grid
//           point before it, with one more reflection onto the exact tangent there: so the frame
//           at an arc length does not depend on the sample count, the rule or the method.
//   up      a fixed up vector projected onto the normal plane ("Z up"). Near the up vector the
//           projection turns fast (and flips where the path passes over it): there the frame is
//           the transport turned by an angle that follows the projection's at most at the rate
//           of the path's largest curvature, and holds still within 1 degree of the up vector;
//           so the up never turns faster than twice the largest curvature, and meets the
//           projection again as soon as that rate allows.
//   frenet  tangent, principal normal, binormal; where the curvature vanishes (inflections,
//           straight runs) the normal is undefined and the last defined one is carried.
//
// Closed curves: a rotation-minimizing frame does not close on itself; its seam angle is
// reported, and ClosedTwist::distribute spreads the smallest correction in (-pi, pi] in arc
// length so that the frame closes. At a cusp (zero speed) the tangent is the one-sided limit.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "splinepace/arc_length.hpp"
#include "splinepace/vec.hpp"

namespace splinepace {

inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return Vec3{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

/// A right-handed orthonormal frame: side = tangent x up.
struct Frame {
  Vec3 tangent, up, side;
};

enum class FrameMode { rmf, frenet, up };
enum class ClosedTwist { distribute, keep };

struct FrameOptions {
  FrameMode mode = FrameMode::rmf;
  /// rmf: the first frame's up (default +Z; where the tangent is within 1 degree of it, the
  /// axis least aligned with the tangent), projected onto the normal plane. up: the up vector.
  std::optional<Vec3> up;
  ClosedTwist closed_twist = ClosedTwist::distribute;
  /// The rmf grid's target: the transport's error in radians over the whole path (estimated).
  double accuracy = 1e-9;
};

/// What the frames did, for the summary.
struct FrameReport {
  std::size_t grid_steps = 0;
  /// The transport's error over the path, estimated from each segment's last doubling of its
  /// steps (the difference, over 15: fourth order); above the accuracy only where a segment
  /// reached the cap of 4096 steps.
  double estimated_error = 0.0;
  /// A closed curve's rotation-minimizing frame: the angle (radians, in (-pi, pi]) about the
  /// tangent from the frame carried once around to the first frame, before any correction.
  std::optional<double> seam_angle;
  /// up: stretches of grid points where the frame did not follow the projection (near the up
  /// vector, or catching up after it).
  std::size_t up_transport_stretches = 0;
  /// frenet: stretches of grid points where the curvature vanishes (the normal carried), and
  /// places where the normal turns by more than 90 degrees between grid points (flips).
  std::size_t frenet_undefined_stretches = 0;
  std::size_t frenet_flips = 0;
};

/// The unit tangent at (segment, t): the unit derivative, or at a zero of the speed its
/// one-sided limit from larger t (the direction of the first non-vanishing derivative).
Vec3 unit_tangent(const Segment<3>& seg, double t);

/// The unit quaternion (w, x, y, z; Hamilton, scalar first) of the rotation taking the local
/// axes to the frame: local `forward` to the tangent, local `up` to the frame's up.
struct Quaternion {
  double w, x, y, z;
};

/// Frames along the path of an arc-length table (3D). Holds a pointer to the table.
class FrameField {
 public:
  /// @throws Error (invalid_argument) for a zero or non-finite up vector, a missing up vector in
  ///         FrameMode::up, or an accuracy outside [1e-14, 1e-2].
  FrameField(const ArcLengthTable<3>& table, FrameOptions options);

  /// The frame at (segment, t), whose arc length from P_1 is s (within [0, path length]),
  /// turned by `roll` radians about the tangent (a bank) after the frame of the mode.
  Frame at(SegmentParam at, double s, double roll = 0.0) const;
  /// The quaternion of the frame there (frame_quaternion with these local axes), its sign
  /// continuous along the path: the one nearer the grid's own quaternion before it, whose signs
  /// were chosen in path order at build time. So q_k . q_(k-1) > 0 for any samples, and the sign
  /// at an arc length does not depend on which samples were taken.
  Quaternion quaternion_at(SegmentParam at, double s, const Vec3& forward, const Vec3& up, double roll = 0.0) const;
  const FrameReport& report() const { return report_; }
  const FrameOptions& options() const { return options_; }

 private:
  /// Every 8th point of a segment's grid (and its start): the march to a sample starts at the
  /// checkpoint before it and repeats the grid's steps, so it gives the grid's own numbers.
  struct Checkpoint {
    Vec3 up;      // the transported reference vector there
    Vec3 normal;  // frenet: the last defined principal normal at or before it (0 if none yet)
    Quaternion q{};  // the frame's quaternion for local x forward, z up, signs continuous in path order
  };
  static constexpr std::size_t checkpoint_every = 8;
  /// The transported reference vector at (segment, t) with unit tangent `tangent`.
  Vec3 carried(SegmentParam at, const Vec3& tangent) const;
  /// frenet: the last defined principal normal at or before grid point `node` of segment i.
  Vec3 carried_normal(std::size_t i, std::size_t node) const;
  double grid_t(std::size_t i, std::size_t j) const;

  const ArcLengthTable<3>* table_;
  FrameOptions options_;
  FrameReport report_;
  std::vector<std::size_t> steps_;             // grid steps per segment (a power of 2, >= 8)
  std::vector<std::size_t> first_checkpoint_;  // each segment's first checkpoint (+ sentinel)
  std::vector<Checkpoint> checkpoints_;
  double seam_ = 0.0;  // the closed twist spread over the path (0 for keep)
  // up: every grid point's arc length and turn from the transport, whether the turn follows the
  // projection there, and each segment's first grid point (a segment's points 0..steps).
  std::vector<double> up_s_, up_angle_;
  std::vector<char> up_tracking_;
  std::vector<std::size_t> up_first_;
};

/// The heading of a planar path: the tangent's angle (radians, from +x towards +y), unwrapped
/// so that it is continuous along the path (it jumps by pi only at a cusp, where the tangent
/// reverses): the turning is followed on a grid of 32 equal parameter steps per segment, so the
/// heading at a place does not depend on which samples are taken.
class HeadingField {
 public:
  explicit HeadingField(const CubicSpline<2>& spline);
  double at(SegmentParam at) const;

 private:
  static constexpr std::size_t steps = 32;
  const CubicSpline<2>* spline_;
  std::vector<double> node_;  // the unwrapped heading at each grid point, each segment's 0..steps-1
};

/// The quaternion of frame f with local axes `forward` and `up` (signed unit axes, e.g. +x and
/// +z, neither the other nor its opposite); its sign is the one Shepperd's method gives.
Quaternion frame_quaternion(const Frame& f, const Vec3& forward, const Vec3& up);

}  // namespace splinepace
