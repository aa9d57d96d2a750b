// One path's samples, block by block: everything a run needs before its first sample (the
// motion, the fast method's inverse, the paper's walk), then any block of samples
// [first, first + n) on demand, on any thread, into column arrays. The single run (run.cpp)
// hands the blocks of a chunk to its workers; a run over many paths (many.cpp) gives each
// worker whole paths. Either way a block's samples depend only on the path and the block's
// place, so the numbers are the same. Internal to the job layer.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "plan.hpp"
#include "splinepace/fast_placement.hpp"
#include "splinepace/job/sample_sink.hpp"
#include "splinepace/large_allocator.hpp"
#include "splinepace/paper_method.hpp"
#include "splinepace/placement.hpp"

namespace splinepace::job {

/// The optional values of one sample.
template <int D>
struct Extras {
  long long lap = 1;
  double time = 0, speed = 0, accel = 0;
  Vec<D> velocity{};
  double a_normal = 0;  // speed^2 kappa
  double v_limit = 0;   // the limits rule's limit curve at the sample
  Quaternion q{1.0, 0.0, 0.0, 0.0};  // 3D frames
  Vec3 frame_tangent{}, frame_up{};
  double heading = 0;  // 2D frames
};

/// Column arrays that workers fill at disjoint rows.
class ChunkColumns {
 public:
  ChunkColumns() = default;
  /// Room for `rows` rows of the columns of `set` (kept when it is big enough already).
  void reserve(const ColumnSet& set, std::size_t rows);
  /// Row i: sample k (1-based) of path `path`; every value is finite, and -0 is written as 0.
  /// @throws Error (computation_failed) naming the sample and the column of a value that is not.
  template <int D>
  void set(std::size_t i, std::size_t k, const Sample<D>& s, const Extras<D>& x, std::size_t path = 0);
  /// Rows [0, size) as a chunk whose first row is row `first` of the output.
  SampleChunk chunk(std::size_t first, std::size_t size) const;

 private:
  std::array<LargeVector<double>, column_count> store_;
  std::array<double*, column_count> ptr_{};
};

/// The samples a worker's scratch holds: a block is placed in runs of this many, so that the
/// scratch stays in the cache and small (a fresh 4 KiB page costs about 9 us to touch on a
/// virtual machine: a block's worth of scratch, 90 pages, was a millisecond per worker per run).
inline constexpr std::size_t scratch_samples = 1024;

/// A worker's arrays for one run of a block, reused from run to run and path to path (fresh
/// pages cost more than the work).
template <int D>
struct Scratch {
  LargeVector<Placement> at;
  LargeVector<double> targets;
  LargeVector<Sample<D>> samples;
  std::optional<expr::SpeedExpression> roll;  // --roll-expr, this worker's own (it is not thread-safe)
  void reserve(std::size_t n);
};

/// What a sampler says about its run: the summary's method part and the numbers a run over many
/// paths adds up.
struct SamplerReport {
  double max_abs_s_error = 0.0;  ///< the method's own bound or measurement of |s - L|
  double step = 0.0;             ///< L / (M - 1), the distance travelled
  std::optional<std::string> warning;
};

/// The exact and fast methods: targets from the motion (or, for the uniform rule, made as they
/// are placed: any count in constant memory), placed block by block.
template <int D>
class WalkSampler {
 public:
  /// @throws Error for --laps on an open path, the rule's errors (a target off an open path,
  ///         a speed that reaches zero), the fast method's build.
  WalkSampler(const SampleSpec& spec, const Plan& plan, const Timing& timing, const Fitted<D>& f);

  std::size_t count() const { return timing_.count; }
  ColumnSet columns() const { return run_columns(spec_, D, false); }
  /// Samples [first, first + n) (0-based, at most placement_block, starting at a multiple of it)
  /// into rows [offset, offset + n) of `columns` (if any) as samples of path `path`; returns their
  /// largest measured |s - L| (0 for the fast method's unverified samples).
  double fill(Scratch<D>& scratch, std::size_t first, std::size_t n, ChunkColumns* columns, std::size_t offset,
              std::size_t path = 0) const;
  SamplerReport report(double measured) const;
  /// The summary's method, fast, count, length, laps, time and error entries.
  void summarize(nlohmann::json& j, double measured) const;
  double rule_ms() const { return rule_ms_; }

 private:
  double fraction(std::size_t k) const;
  /// fill() for at most scratch_samples samples.
  double fill_run(Scratch<D>& scratch, std::size_t first, std::size_t n, ChunkColumns* columns, std::size_t offset,
                  std::size_t path) const;
  void add_extras(std::size_t k, const Placement& p, Sample<D>& s, Extras<D>& x) const;
  /// The frame's columns of a sample at arc length `within` of one lap.
  void add_frame(Scratch<D>& sc, const Sample<D>& s, double within, Extras<D>& x) const;

  const SampleSpec& spec_;
  const std::optional<TimeOptimalProfile<D>> profile_;  // the limits rule's
  const Timing timing_;
  const Fitted<D>& f_;
  const std::size_t laps_;
  const double length_, travelled_, step_;
  const bool stream_, fast_, verify_, closed_;
  Motion motion_;
  std::optional<FastInverse<D>> inverse_;
  std::optional<FrameField> frames_;     // 3D with --frame
  std::optional<HeadingField> heading_;  // 2D with --frame
  double rule_ms_ = 0.0, fast_build_ms_ = 0.0, frames_ms_ = 0.0;
};

/// The paper's method: the whole walk when made (it is sequential and needs the end
/// correction), then the samples block by block.
class PaperSampler {
 public:
  /// @throws Error for --laps, a rule that goes backwards, the walk's errors.
  PaperSampler(const SampleSpec& spec, const Plan& plan, const Timing& timing, const Fitted<2>& f);

  std::size_t count() const { return timing_.count; }
  ColumnSet columns() const { return {2, false, timing_.duration.has_value()}; }
  double fill(Scratch<2>& scratch, std::size_t first, std::size_t n, ChunkColumns* columns, std::size_t offset,
              std::size_t path = 0) const;
  SamplerReport report(double measured) const;
  void summarize(nlohmann::json& j, double measured) const;
  double place_ms() const { return place_ms_; }

 private:
  const SampleSpec& spec_;
  const Timing timing_;
  const Fitted<2>& f_;
  Motion motion_;
  PaperResult result_;
  PaperAccuracy accuracy_;
  double place_ms_ = 0.0;
};

}  // namespace splinepace::job
