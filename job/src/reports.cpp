#include "splinepace/job/reports.hpp"

#include "splinepace/implicit.hpp"
#include "splinepace/job/path.hpp"
#include "splinepace/measures.hpp"
#include "usage.hpp"

namespace splinepace::job {

nlohmann::json measure_report(const MeasureSpec& spec, const PointData& points) {
  if (spec.m1 < 1 || spec.m1 > 1000000) usage_error("--m1 " + std::to_string(spec.m1) + " is outside [1, 1000000]");
  const Path path(points, spec.fit);
  return path.visit([&](const auto& f) {
    nlohmann::json j = path.summary();
    j["length"] = f.table.path_length();
    j["m1"] = spec.m1;
    j["polyline_length"] = method1_length(f.spline, spec.m1);
    nlohmann::json segs = nlohmann::json::array();
    for (std::size_t i = 0; i < f.spline.segments().size(); ++i) {
      nlohmann::json s{{"segment", i + 1}, {"t_length", f.spline.segments()[i].h}, {"length", f.table.segment_length(i)}};
      if (i >= f.spline.path_segment_count()) s["runout"] = true;
      segs.push_back(std::move(s));
    }
    j["segments"] = std::move(segs);
    return j;
  });
}

nlohmann::json implicit_report(const ImplicitSpec& spec, const PointData& points) {
  if (points.dimension != 2)
    usage_error(points.source + ": the implicit form of [HN] eq. (2) is defined for planar curves only; this input is 3D");
  const Path path(points, spec.fit);
  static constexpr const char* names[] = {"A", "B", "C", "D", "E", "F", "G", "H", "I", "J"};
  return path.visit([&](const auto& f) -> nlohmann::json {
    if constexpr (std::decay_t<decltype(f.spline)>::dimension != 2) {
      return {};
    } else {
      nlohmann::json segs = nlohmann::json::array();
      for (std::size_t i = 0; i < f.spline.segments().size(); ++i) {
        const Segment<2>& seg = f.spline.segments()[i];
        const ImplicitCubic c = spec.local ? implicitize_local(seg) : implicitize(seg);
        nlohmann::json j{{"segment", i + 1},
                         {"t_length", seg.h},
                         {"a", {seg.a[0][0], seg.a[1][0], seg.a[2][0], seg.a[3][0]}},
                         {"b", {seg.a[0][1], seg.a[1][1], seg.a[2][1], seg.a[3][1]}}};
        for (std::size_t k = 0; k < 10; ++k) j[names[k]] = c.coeff[k];
        if (spec.local) j["origin"] = {c.origin[0], c.origin[1]};
        if (i >= f.spline.path_segment_count()) j["runout"] = true;
        segs.push_back(std::move(j));
      }
      return {{"form", spec.local ? "local" : "global"}, {"segments", std::move(segs)}};
    }
  });
}

}  // namespace splinepace::job
