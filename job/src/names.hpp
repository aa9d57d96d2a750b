// The names the options and the summary give to the library's choices, in one place each.
// Internal to the job layer.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "splinepace/cubic_spline.hpp"
#include "splinepace/curvature_rule.hpp"
#include "splinepace/job/sample_spec.hpp"
#include "splinepace/paper_method.hpp"

namespace splinepace::job::names {

template <class E, std::size_t N>
using Choices = std::array<std::pair<const char*, E>, N>;

inline constexpr Choices<Curve, 4> curves{{{"natural", Curve::natural},
                                            {"catmull-rom", Curve::catmull_rom},
                                            {"kochanek-bartels", Curve::kochanek_bartels},
                                            {"bezier", Curve::bezier}}};
inline constexpr Choices<Parameterization, 3> params{{{"chord", Parameterization::chord},
                                                      {"centripetal", Parameterization::centripetal},
                                                      {"uniform", Parameterization::uniform}}};
inline constexpr Choices<EndCondition, 4> ends{{{"natural", EndCondition::natural},
                                                {"clamped", EndCondition::clamped},
                                                {"periodic", EndCondition::periodic},
                                                {"not-a-knot", EndCondition::not_a_knot}}};
inline constexpr Choices<ExtraPoint, 3> extras{
    {{"none", ExtraPoint::none}, {"last", ExtraPoint::last}, {"reflect", ExtraPoint::reflect}}};
inline constexpr Choices<ClosedTwist, 2> closed_twists{{{"distribute", ClosedTwist::distribute}, {"keep", ClosedTwist::keep}}};
inline constexpr Choices<OnError, 2> on_errors{{{"stop", OnError::stop}, {"skip", OnError::skip}}};
inline constexpr Choices<Method, 3> methods{{{"exact", Method::exact}, {"paper", Method::paper}, {"fast", Method::fast}}};
inline constexpr Choices<LengthAxis, 2> lengths{{{"poly", LengthAxis::polyline}, {"exact", LengthAxis::exact}}};
inline constexpr Choices<Carry, 2> carries{{{"euclid", Carry::euclid}, {"linear", Carry::linear}}};
inline constexpr Choices<Correction, 3> corrections{
    {{"param", Correction::param}, {"index", Correction::index}, {"none", Correction::none}}};
inline constexpr Choices<Gradient, 3> gradients{{{"implicit", Gradient::implicit},
                                                 {"implicit-local", Gradient::implicit_local},
                                                 {"parametric", Gradient::parametric}}};
inline constexpr Choices<CurvatureQuantity, 2> quantities{
    {{"K", CurvatureQuantity::K}, {"kappa", CurvatureQuantity::kappa}}};
inline constexpr Choices<CurvatureMeasure, 2> measures{
    {{"length", CurvatureMeasure::length}, {"dt", CurvatureMeasure::parameter}}};
inline constexpr std::array<const char*, 8> rules{"uniform", "accel", "ease", "speed", "curvature", "increments",
                                                   "positions", "limits"};

template <class E, std::size_t N>
const char* name_of(const Choices<E, N>& choices, E value) {
  for (const auto& [name, v] : choices)
    if (v == value) return name;
  return "?";
}

/// "a, b, c" of the names, for messages.
template <class List>
std::string listed(const List& names) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    if constexpr (requires { n.first; }) out += n.first;
    else out += n;
  }
  return out;
}

}  // namespace splinepace::job::names
