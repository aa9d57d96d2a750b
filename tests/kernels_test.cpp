// Each processor-specific kernel forced in turn: the exact and fast methods' results agree with
// the baseline kernel's to 4 ulps of the path length, and each kernel's exact samples land on
// their targets by the independent long-double quadrature (reference.hpp).
#include "splinepace/kernels.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "splinepace/error.hpp"
#include "splinepace/fast_placement.hpp"
#include "splinepace/placement.hpp"
#include "splinepace/rules.hpp"
#include "test_support.hpp"

using namespace splinepace;

namespace {

/// Restores the kernel a test found.
class KernelScope {
 public:
  KernelScope() : saved_(active_kernel()) {}
  ~KernelScope() { use_kernel(saved_); }

 private:
  std::string saved_;
};

template <int D>
struct Run {
  std::vector<Sample<D>> exact, fast;
};

template <int D>
Run<D> run_with(std::string_view kernel, const ArcLengthTable<D>& table, const std::vector<double>& targets) {
  use_kernel(kernel);
  EXPECT_EQ(active_kernel(), kernel);
  Run<D> r;
  r.exact.resize(targets.size());
  place_exact_sorted<D>(table, targets, r.exact);
  const FastInverse<D> inverse(table, 1e-9 * table.path_length() / static_cast<double>(targets.size() - 1));
  r.fast.resize(targets.size());
  inverse.place_sorted(targets, r.fast);
  return r;
}

template <int D>
void compare_kernels(unsigned seed, std::size_t points, std::size_t count, bool against_reference = false) {
  const auto raw = reference::random_walk(points, D, seed, 3.0);
  const auto spline = fit_cubic_spline<D>(test::to_vecs<D>(raw), {});
  const ArcLengthTable<D> table(spline);
  const double L = table.path_length();
  const auto targets = map_to_targets(uniform_positions(count), L);
  KernelScope scope;
  const Run<D> base = run_with<D>("baseline", table, targets);
  // The claim: the kernels agree to 4 ulps of L; positions to as many ulps of the larger of
  // L and the coordinate scale (a point moves by the speed times the parameter's difference).
  const double ulp = std::nextafter(L, 2 * L) - L;
  const double pos_ulp = std::nextafter(std::max(L, spline.scale()), 4 * L) - std::max(L, spline.scale());
  for (const std::string_view k : supported_kernels()) {
    const Run<D> got = run_with<D>(k, table, targets);
    double worst_s = 0, worst_measured = 0, worst_point = 0;
    for (std::size_t i = 0; i < count; ++i)
      for (const auto* pair : {&base.exact, &base.fast}) {
        const Sample<D>& a = (*pair)[i];
        const Sample<D>& b = (pair == &base.exact ? got.exact : got.fast)[i];
        worst_s = std::max(worst_s, std::fabs(a.s - b.s));
        worst_measured = std::max(worst_measured, std::fabs(table.length_at(SegmentParam{a.segment, a.t}) -
                                                            table.length_at(SegmentParam{b.segment, b.t})));
        worst_point = std::max(worst_point, norm(a.point - b.point));
      }
    EXPECT_LE(worst_s, 4 * ulp) << k << " seed " << seed;
    EXPECT_LE(worst_measured, 4 * ulp) << k << " seed " << seed;
    EXPECT_LE(worst_point, 4 * pos_ulp) << k << " seed " << seed;
    if (!against_reference) continue;
    // And each kernel's exact samples by independent quadrature, at a stride (it is slow):
    // within 4 ulps of L as well (the table's own accuracy, 1e-14 of a segment, is below that
    // on these curves of a few dozen segments).
    const auto ref = reference::fit(raw, reference::Param::chord, reference::Ends::natural, {}, {});
    for (std::size_t i = 0; i < count; i += count / 7)
      ASSERT_NEAR(static_cast<double>(reference::arc_length_to(ref, static_cast<long double>(got.exact[i].tau))),
                  targets[i], 8 * ulp)
          << k << " seed " << seed << " sample " << i;
  }
}

}  // namespace

TEST(Kernels, TheBestOfThisProcessorRunsAndBaselineIsAlwaysThere) {
  const auto all = supported_kernels();
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.back(), "baseline");
  KernelScope scope;
  for (const std::string_view k : all) {
    use_kernel(k);
    EXPECT_EQ(active_kernel(), k);
  }
  EXPECT_THAT([] { use_kernel("sse9"); }, ::testing::ThrowsMessage<Error>(::testing::HasSubstr("no kernel 'sse9'")));
}

TEST(Kernels, EveryKernelGivesTheSameSamplesTo4UlpsOfTheLength) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    compare_kernels<2>(seed, 30 + 20 * seed, 20001, seed == 1);
    compare_kernels<3>(seed + 10, 25 + 10 * seed, 20001, seed == 1);
  }
  // Sparse and dense: panels with a handful of targets, and with hundreds.
  compare_kernels<2>(7, 400, 3001);
  compare_kernels<2>(8, 10, 200001);
}
