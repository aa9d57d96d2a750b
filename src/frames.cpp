// Frames along a 3D path: the rotation-minimizing transport by double reflection on a grid, the
// up-vector and Frenet frames built on it, and the frames' quaternions.
#include "splinepace/frames.hpp"

#include <algorithm>
#include <iterator>
#include <cmath>
#include <string>

#include "splinepace/error.hpp"

namespace splinepace {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kCosOneDegree = std::cos(kPi / 180.0);

/// The step of a grid of `steps` equal steps over [0, h] that holds t (the last for t = h).
std::size_t step_holding(double t, double h, std::size_t steps) {
  return std::min(static_cast<std::size_t>(std::clamp(t, 0.0, h) / h * static_cast<double>(steps)), steps - 1);
}

Vec3 normalized(const Vec3& v) { return v * (1.0 / norm(v)); }

/// v without its component along the unit vector n, normalized (v must not be parallel to n).
Vec3 orthogonal_part(const Vec3& v, const Vec3& n) { return normalized(v - n * dot(v, n)); }

/// Rotates v (orthogonal to the unit axis n) by `angle` about n.
Vec3 turn(const Vec3& v, const Vec3& n, double angle) {
  return v * std::cos(angle) + cross(n, v) * std::sin(angle);
}

/// The angle about the unit axis n from a to b (both orthogonal to n), in (-pi, pi].
double angle_about(const Vec3& a, const Vec3& b, const Vec3& n) {
  return std::atan2(dot(cross(a, b), n), dot(a, b));
}

/// One double-reflection step (Wang et al. 2008): the reference vector r at (x0, t0) carried to
/// (x1, t1) by the reflection in the plane bisecting x0 x1, then the one taking the reflected
/// tangent to t1; kept orthonormal to t1 against rounding.
Vec3 reflect_step(const Vec3& x0, const Vec3& t0, const Vec3& r0, const Vec3& x1, const Vec3& t1) {
  const Vec3 v1 = x1 - x0;
  const double c1 = dot(v1, v1);
  Vec3 r = r0, t = t0;
  if (c1 > 0.0) {
    r = r0 - v1 * (2.0 / c1 * dot(v1, r0));
    t = t0 - v1 * (2.0 / c1 * dot(v1, t0));
  }
  const Vec3 v2 = t1 - t;
  const double c2 = dot(v2, v2);
  if (c2 > 0.0) r = r - v2 * (2.0 / c2 * dot(v2, r));
  return orthogonal_part(r, t1);
}

/// The up the frame starts from: `up` projected onto the normal plane of `tangent`; where the
/// tangent is within 1 degree of it, the axis least aligned with the tangent instead.
Vec3 starting_up(const Vec3& tangent, const Vec3& up) {
  if (std::fabs(dot(tangent, up)) <= kCosOneDegree) return orthogonal_part(up, tangent);
  std::size_t least = 0;
  for (std::size_t c = 1; c < 3; ++c)
    if (std::fabs(tangent[c]) < std::fabs(tangent[least])) least = c;
  Vec3 axis{};
  axis[least] = 1.0;
  return orthogonal_part(axis, tangent);
}

/// The principal normal at (seg, t), or nothing where the curvature vanishes (below 1e-9 of
/// the path's scale's curvature 1/scale, or the second derivative along the tangent).
std::optional<Vec3> principal_normal(const Segment<3>& seg, double t, const Vec3& tangent, double scale) {
  const Vec3 d1 = seg.first_derivative(t), d2 = seg.second_derivative(t);
  const Vec3 across = d2 - tangent * dot(d2, tangent);
  const double speed2 = dot(d1, d1);
  const double kappa = norm(across) / speed2;  // |P' x P''| / |P'|^3
  if (!(kappa * scale > 1e-9) || !std::isfinite(kappa)) return std::nullopt;
  return normalized(across);
}

double dot4(const Quaternion& a, const Quaternion& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
Quaternion negated(const Quaternion& q) { return {-q.w, -q.x, -q.y, -q.z}; }
Quaternion multiply(const Quaternion& a, const Quaternion& b) {  // Hamilton product a b
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

/// The rotation L0 L^T taking the local axes (forward, up, forward x up) to (x, z, x x z): so
/// that frame_quaternion(f, forward, up) = +-frame_quaternion(f, x, z) local_change(forward, up).
Quaternion local_change(const Vec3& forward, const Vec3& up) {
  const Vec3 x{{1.0, 0.0, 0.0}}, z{{0.0, 0.0, 1.0}};
  return frame_quaternion(Frame{x, z, cross(x, z)}, forward, up);
}

}  // namespace

Vec3 unit_tangent(const Segment<3>& seg, double t) {
  const Vec3 d1 = seg.first_derivative(t);
  const double n1 = norm(d1);
  const double scale = max_abs(seg.a[1]) + max_abs(seg.a[2]) * seg.h + max_abs(seg.a[3]) * seg.h * seg.h;
  if (n1 > 1e-12 * scale) return d1 * (1.0 / n1);
  // A zero of the speed (a cusp): P'(t + e) ~ e P''(t) (+ e^2/2 P'''), so the limit from
  // larger t is the direction of the first derivative that does not vanish.
  const Vec3 d2 = seg.second_derivative(t);
  if (norm(d2) > 1e-12 * scale / std::max(seg.h, 1e-300)) return normalized(d2);
  return normalized(seg.third_derivative());
}

FrameField::FrameField(const ArcLengthTable<3>& table, FrameOptions options) : table_(&table), options_(options) {
  if (options_.up) {
    if (!all_finite(*options_.up) || !(norm(*options_.up) > 0.0))
      throw Error(ErrorCode::invalid_argument, "the up vector must be finite and not zero");
    options_.up = normalized(*options_.up);
  } else if (options_.mode == FrameMode::up) {
    throw Error(ErrorCode::invalid_argument, "the up frame needs an up vector");
  }
  if (!(options_.accuracy >= 1e-14 && options_.accuracy <= 1e-2))
    throw Error(ErrorCode::invalid_argument, "the frames' accuracy must lie in [1e-14, 1e-2] radians");
  const CubicSpline<3>& spline = table.spline();
  const auto segments = spline.segments();
  const std::size_t n_seg = spline.path_segment_count();
  const double total = table.path_length(), scale = spline.scale();
  const Vec3 up_vector = options_.up.value_or(Vec3{{0.0, 0.0, 1.0}});
  const auto near_up = [&](const Vec3& tangent) {
    return options_.mode == FrameMode::up && std::fabs(dot(tangent, up_vector)) > kCosOneDegree;
  };
  // The projection's angle from the transported vector, where the tangent is not near the up.
  const auto offset = [&](const Vec3& r, const Vec3& tangent) {
    return angle_about(r, orthogonal_part(up_vector, tangent), tangent);
  };

  // The rotation-minimizing transport, segment by segment, the steps doubled until the end
  // vector agrees with the one at half the steps to the segment's share of the accuracy.
  Vec3 r = starting_up(unit_tangent(segments[0], 0.0), up_vector);
  const auto march = [&](const Segment<3>& seg, Vec3 u, std::size_t steps) {
    Vec3 x = seg.position(0.0), t = unit_tangent(seg, 0.0);
    for (std::size_t j = 1; j <= steps; ++j) {
      const double tj = seg.h * static_cast<double>(j) / static_cast<double>(steps);
      const Vec3 xj = seg.position(tj), tan = unit_tangent(seg, tj);
      u = reflect_step(x, t, u, xj, tan);
      x = xj, t = tan;
    }
    return u;
  };
  std::optional<Vec3> last_normal;  // frenet
  bool in_gap = false;
  // up: at every grid point its arc length, the projection's angle from the transport (NaN
  // within the 1 degree cone) and the curvature, for the turn computed after the walk.
  std::vector<double> node_offset;
  double kappa_max = 0.0;
  first_checkpoint_.push_back(0);
  for (std::size_t i = 0; i < n_seg; ++i) {
    const Segment<3>& seg = segments[i];
    const double share = total > 0.0 ? options_.accuracy * table.segment_length(i) / total : options_.accuracy;
    std::size_t steps = 8;
    Vec3 previous = march(seg, r, 4);
    for (;;) {
      const Vec3 current = march(seg, r, steps);
      const double diff = norm(current - previous);
      if (diff <= share || steps >= 4096) {
        report_.estimated_error += diff / 15.0;
        break;
      }
      previous = current;
      steps *= 2;
    }
    steps_.push_back(steps);
    report_.grid_steps += steps;
    // The grid itself: checkpoints, and what the up and Frenet frames need of every point.
    if (options_.mode == FrameMode::up) up_first_.push_back(up_s_.size());
    Vec3 x = seg.position(0.0), t = unit_tangent(seg, 0.0), u = r;
    for (std::size_t j = 0;; ++j) {
      if (j > 0) {
        const double tj = grid_t(i, j);
        const Vec3 xj = seg.position(tj), tan = unit_tangent(seg, tj);
        u = reflect_step(x, t, u, xj, tan);
        x = xj, t = tan;
      }
      if (options_.mode == FrameMode::frenet) {
        const std::optional<Vec3> n = principal_normal(seg, grid_t(i, j), t, scale);
        if (n) {
          if (last_normal && dot(*n, *last_normal) < 0.0) ++report_.frenet_flips;
          last_normal = n;
          in_gap = false;
        } else if (!in_gap) {
          ++report_.frenet_undefined_stretches;
          in_gap = true;
        }
      }
      if (options_.mode == FrameMode::up) {
        up_s_.push_back(table.length_at(SegmentParam{i, grid_t(i, j)}));
        node_offset.push_back(near_up(t) ? std::nan("") : offset(u, t));
        const Vec3 d1 = seg.first_derivative(grid_t(i, j)), d2 = seg.second_derivative(grid_t(i, j));
        const double k = norm(cross(d1, d2)) / (dot(d1, d1) * norm(d1));
        if (std::isfinite(k)) kappa_max = std::max(kappa_max, k);
      }
      if (j == steps) break;
      if (j % checkpoint_every == 0) checkpoints_.push_back({u, last_normal.value_or(Vec3{}), Quaternion{}});
    }
    r = u;
    first_checkpoint_.push_back(checkpoints_.size());
  }
  if (options_.mode == FrameMode::up) {
    // The turn about the tangent from the transport to the frame, in path order: it follows the
    // projection's angle, at most kappa_max per unit of arc length (so the up turns by at most
    // twice the largest curvature times the distance: the transport's own turn is at most
    // kappa), and holds still within the cone, where the projection is undefined.
    up_angle_.resize(node_offset.size());
    up_tracking_.resize(node_offset.size());
    double angle = 0.0;
    bool tracking = false;
    for (std::size_t n = 0; n < node_offset.size(); ++n) {
      const double target = node_offset[n];
      if (n == 0) {
        angle = std::isnan(target) ? 0.0 : target;
        tracking = !std::isnan(target);
      } else if (!std::isnan(target)) {
        const double want = std::remainder(target - angle, 2.0 * kPi), limit = kappa_max * (up_s_[n] - up_s_[n - 1]);
        angle += std::clamp(want, -limit, limit);
        tracking = std::fabs(want) <= limit;
      } else {
        tracking = false;
      }
      if (!tracking && (n == 0 || up_tracking_[n - 1])) ++report_.up_transport_stretches;
      up_angle_[n] = angle;
      up_tracking_[n] = tracking;
    }
  }
  if (options_.mode == FrameMode::rmf && spline.closed()) {
    const Vec3 t0 = unit_tangent(segments[0], 0.0);
    const double seam = angle_about(orthogonal_part(r, t0), checkpoints_.front().up, t0);
    report_.seam_angle = seam;
    if (options_.closed_twist == ClosedTwist::distribute) seam_ = seam;
  }
  // The checkpoints' quaternions, their signs chosen in path order (the reference of quaternion_at).
  const Vec3 x_axis{{1.0, 0.0, 0.0}}, z_axis{{0.0, 0.0, 1.0}};
  std::optional<Quaternion> previous;
  for (std::size_t i = 0; i < n_seg; ++i)
    for (std::size_t c = first_checkpoint_[i]; c < first_checkpoint_[i + 1]; ++c) {
      const SegmentParam at{i, grid_t(i, (c - first_checkpoint_[i]) * checkpoint_every)};
      Quaternion q = frame_quaternion(this->at(at, table.length_at(at)), x_axis, z_axis);
      if (previous && dot4(q, *previous) < 0.0) q = negated(q);
      checkpoints_[c].q = q;
      previous = q;
    }
}

Quaternion FrameField::quaternion_at(SegmentParam at, double s, const Vec3& forward, const Vec3& up,
                                     double roll) const {
  const Frame f = this->at(at, s, roll);
  Quaternion q = frame_quaternion(f, forward, up);
  // The reference in these axes: the checkpoint's (x forward, z up) times the constant rotation
  // from these axes to those, which keeps the references' signs continuous.
  const std::size_t node = step_holding(at.t, table_->spline().segments()[at.segment].h, steps_[at.segment]);
  const Quaternion& base = checkpoints_[first_checkpoint_[at.segment] + node / checkpoint_every].q;
  const Quaternion change = local_change(forward, up);
  // A roll turns the frame about its tangent after the base frame: the reference turns with it.
  const double c = std::cos(0.5 * roll), sn = std::sin(0.5 * roll);
  const Quaternion bank{c, sn * f.tangent[0], sn * f.tangent[1], sn * f.tangent[2]};
  if (dot4(q, multiply(bank, multiply(base, change))) < 0.0) q = negated(q);
  return q;
}

namespace {
/// The direction of travel at (seg, t): P', or at a zero of the speed its one-sided limit P''.
double heading_of(const Segment<2>& seg, double t) {
  Vec2 d = seg.first_derivative(t);
  if (max_abs(d) <= 1e-12 * (max_abs(seg.a[1]) + max_abs(seg.a[2]) * seg.h + max_abs(seg.a[3]) * seg.h * seg.h))
    d = seg.second_derivative(t);
  return std::atan2(d[1], d[0]);
}
}  // namespace

HeadingField::HeadingField(const CubicSpline<2>& spline) : spline_(&spline) {
  const auto segments = spline.segments();
  double heading = 0.0, previous = 0.0;
  bool first = true;
  for (std::size_t i = 0; i < spline.path_segment_count(); ++i)
    for (std::size_t j = 0; j < steps; ++j) {
      const Segment<2>& seg = segments[i];
      const double raw = heading_of(seg, seg.h * static_cast<double>(j) / static_cast<double>(steps));
      heading = first ? raw : heading + std::remainder(raw - previous, 2.0 * kPi);
      previous = raw;
      first = false;
      node_.push_back(heading);
    }
}

double HeadingField::at(SegmentParam at) const {
  const Segment<2>& seg = spline_->segments()[at.segment];
  const double t = std::min(std::max(at.t, 0.0), seg.h);
  const std::size_t j = step_holding(t, seg.h, steps);
  const double base = node_[at.segment * steps + j];
  const double there = heading_of(seg, seg.h * static_cast<double>(j) / static_cast<double>(steps));
  return base + std::remainder(heading_of(seg, t) - there, 2.0 * kPi);
}

double FrameField::grid_t(std::size_t i, std::size_t j) const {
  const double h = table_->spline().segments()[i].h;
  return h * static_cast<double>(j) / static_cast<double>(steps_[i]);
}

Vec3 FrameField::carried(SegmentParam at, const Vec3& tangent) const {
  const Segment<3>& seg = table_->spline().segments()[at.segment];
  const double t = std::min(std::max(at.t, 0.0), seg.h);
  const std::size_t node = step_holding(t, seg.h, steps_[at.segment]);
  std::size_t j = node / checkpoint_every * checkpoint_every;
  Vec3 u = checkpoints_[first_checkpoint_[at.segment] + j / checkpoint_every].up;
  Vec3 x = seg.position(grid_t(at.segment, j)), tan = unit_tangent(seg, grid_t(at.segment, j));
  for (; j < node; ++j) {  // the grid's own steps, then one onto t
    const double tj = grid_t(at.segment, j + 1);
    const Vec3 xj = seg.position(tj), tj_tan = unit_tangent(seg, tj);
    u = reflect_step(x, tan, u, xj, tj_tan);
    x = xj, tan = tj_tan;
  }
  return reflect_step(x, tan, u, seg.position(t), tangent);
}

Vec3 FrameField::carried_normal(std::size_t i, std::size_t node) const {
  const Segment<3>& seg = table_->spline().segments()[i];
  std::size_t j = node / checkpoint_every * checkpoint_every;
  Vec3 normal = checkpoints_[first_checkpoint_[i] + j / checkpoint_every].normal;
  for (; j <= node; ++j) {
    const double tj = grid_t(i, j);
    if (const auto n = principal_normal(seg, tj, unit_tangent(seg, tj), table_->spline().scale())) normal = *n;
  }
  return normal;
}

Frame FrameField::at(SegmentParam at, double s, double roll) const {
  const CubicSpline<3>& spline = table_->spline();
  const Segment<3>& seg = spline.segments()[at.segment];
  const Vec3 tangent = unit_tangent(seg, at.t);
  Vec3 up;
  switch (options_.mode) {
    case FrameMode::rmf: {
      const double total = table_->path_length();
      up = carried(at, tangent);
      if (seam_ != 0.0 && total > 0.0) up = turn(up, tangent, seam_ * (s / total));
      break;
    }
    case FrameMode::up: {
      // Between two grid points that follow the projection, the projection itself; else the
      // transport turned by the angle interpolated in arc length.
      const std::size_t n = up_first_[at.segment] + step_holding(at.t, seg.h, steps_[at.segment]);
      if (up_tracking_[n] && up_tracking_[n + 1] && std::fabs(dot(tangent, *options_.up)) <= kCosOneDegree) {
        up = orthogonal_part(*options_.up, tangent);
      } else {
        const double ds = up_s_[n + 1] - up_s_[n];
        const double f = ds > 0.0 ? std::clamp((s - up_s_[n]) / ds, 0.0, 1.0) : 0.0;
        up = turn(carried(at, tangent), tangent, up_angle_[n] + f * (up_angle_[n + 1] - up_angle_[n]));
      }
      break;
    }
    case FrameMode::frenet: {
      if (const std::optional<Vec3> n = principal_normal(seg, at.t, tangent, spline.scale())) {
        up = *n;
      } else {
        const Vec3 carry = carried_normal(at.segment, step_holding(at.t, seg.h, steps_[at.segment]));
        // Before the first defined normal (a straight start) or on a straight path: the transport.
        const Vec3 projected = carry - tangent * dot(carry, tangent);
        up = dot(projected, projected) > 1e-24 ? normalized(projected) : carried(at, tangent);
      }
      break;
    }
  }
  if (roll != 0.0) up = turn(up, tangent, roll);
  return {tangent, up, cross(tangent, up)};
}

Quaternion frame_quaternion(const Frame& f, const Vec3& forward, const Vec3& up) {
  // R = W L^T with W = [tangent up side] and L = [forward up forward x up] (columns): R takes
  // each local axis to its frame vector.
  const Vec3 local_side = cross(forward, up);
  double m[3][3];
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c)
      m[r][c] = f.tangent[r] * forward[c] + f.up[r] * up[c] + f.side[r] * local_side[c];
  // Shepperd's method: from the largest of w, x, y, z, so no division by a small number.
  const double trace = m[0][0] + m[1][1] + m[2][2];
  Quaternion q{};
  if (trace >= m[0][0] && trace >= m[1][1] && trace >= m[2][2]) {
    const double w4 = 2.0 * std::sqrt(1.0 + trace);
    q = {0.25 * w4, (m[2][1] - m[1][2]) / w4, (m[0][2] - m[2][0]) / w4, (m[1][0] - m[0][1]) / w4};
  } else if (m[0][0] >= m[1][1] && m[0][0] >= m[2][2]) {
    const double x4 = 2.0 * std::sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]);
    q = {(m[2][1] - m[1][2]) / x4, 0.25 * x4, (m[0][1] + m[1][0]) / x4, (m[0][2] + m[2][0]) / x4};
  } else if (m[1][1] >= m[2][2]) {
    const double y4 = 2.0 * std::sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]);
    q = {(m[0][2] - m[2][0]) / y4, (m[0][1] + m[1][0]) / y4, 0.25 * y4, (m[1][2] + m[2][1]) / y4};
  } else {
    const double z4 = 2.0 * std::sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]);
    q = {(m[1][0] - m[0][1]) / z4, (m[0][2] + m[2][0]) / z4, (m[1][2] + m[2][1]) / z4, 0.25 * z4};
  }
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

}  // namespace splinepace
