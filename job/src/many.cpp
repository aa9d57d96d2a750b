// Many paths in one run: batches of paths fitted on the workers (each worker a contiguous range,
// balanced by points), then windows of whole paths sampled on the workers (balanced by samples)
// into one chunk each, handed to the sink in path order. Every path is fitted and sampled
// exactly as run_sample does it alone, on one thread: the numbers do not depend on the batch,
// the window or the worker.
#include "splinepace/job/many.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <variant>

#include "emit.hpp"
#include "names.hpp"
#include "plan.hpp"
#include "sampler.hpp"
#include "splinepace/error.hpp"
#include "splinepace/job/path.hpp"
#include "usage.hpp"
#include "worker_pool.hpp"

namespace splinepace::job {
namespace {

using Clock = std::chrono::steady_clock;

/// A batch holds at most this many paths, or points (and at least one path).
constexpr std::size_t batch_paths = 1024;
constexpr std::size_t batch_points = std::size_t{1} << 20;

using Sampler = std::variant<std::monostate, WalkSampler<2>, WalkSampler<3>, PaperSampler>;

/// One path of a batch: its curve, its sampler, or why it failed.
struct Slot {
  std::optional<Path> path;
  Sampler sampler;
  std::size_t count = 0;
  double worst = 0.0;  // the largest measured |s - L|
  bool failed = false;
  ErrorCode code = ErrorCode::invalid_argument;
  std::string message;  // located: "FILE:LINE: path ID: ..."
};

/// The message of a path's error, starting with the path's place: the point's "FILE:LINE" when
/// the library named one, else the path's first line.
std::string located(const PointData& p, const std::string& id, const std::string& what) {
  const std::string name = "path '" + id + "': ";
  const std::string prefix = p.source + ":";
  if (what.compare(0, prefix.size(), prefix) == 0) {
    // "FILE:LINE: what" or "FILE: what": the path goes after the place.
    std::size_t at = prefix.size() - 1;
    if (at + 1 < what.size() && what[at + 1] >= '0' && what[at + 1] <= '9') at = what.find(": ", prefix.size());
    if (at != std::string::npos && what.compare(at, 2, ": ") == 0)
      return what.substr(0, at + 2) + name + what.substr(at + 2);
  }
  const std::string where =
      p.lines.empty() || p.lines.front() == 0 ? p.source : p.source + ":" + std::to_string(p.lines.front());
  return where + ": " + name + what;
}

/// Boundaries of `parts` contiguous ranges of items [0, n) with about equal total weight.
template <class Weight>
std::vector<std::size_t> split(std::size_t n, unsigned parts, Weight weight) {
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + weight(i);
  std::vector<std::size_t> at(parts + 1, n);
  at[0] = 0;
  for (unsigned w = 1; w < parts; ++w) {
    const double goal = prefix[n] * static_cast<double>(w) / static_cast<double>(parts);
    at[w] = static_cast<std::size_t>(std::lower_bound(prefix.begin(), prefix.end(), goal) - prefix.begin());
    at[w] = std::clamp(at[w], at[w - 1], n);
  }
  return at;
}

class ManyRun {
 public:
  ManyRun(const SampleSpec& spec, const PathSet& set, SampleSink& sink)
      : spec_(spec), set_(set), sink_(sink), pool_(workers()), plans_(pool_.size()), scratch2_(pool_.size()),
        scratch3_(pool_.size()) {}

  nlohmann::json run();

 private:
  unsigned workers() const {
    const unsigned wanted = spec_.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : spec_.threads;
    return static_cast<unsigned>(std::clamp<std::size_t>(set_.paths.size(), 1, wanted));
  }
  void prepare(Slot& slot, std::size_t index, const Plan& plan) const;
  double fill(const Slot& slot, unsigned part, std::size_t first, std::size_t n, ChunkColumns* columns,
              std::size_t offset, std::size_t index);
  void sample_window(Slot* slots, std::size_t base, const std::vector<std::size_t>& window);
  void sample_alone(Slot& slot, std::size_t index);
  [[noreturn]] void stop(const Slot& slot) const { throw Error(slot.code, slot.message); }
  void account(const Slot& slot, std::size_t index);
  nlohmann::json summary(double ms) const;

  const SampleSpec& spec_;
  const PathSet& set_;
  SampleSink& sink_;
  WorkerPool pool_;
  std::vector<std::optional<Plan>> plans_;  // one per worker: an expression keeps evaluation state
  std::vector<Scratch<2>> scratch2_;
  std::vector<Scratch<3>> scratch3_;
  ColumnSet columns_;
  ChunkColumns chunk_;
  bool keep_ = false;
  std::size_t rows_ = 0, done_ = 0;

  // What the summary adds up.
  struct Failure {
    std::size_t index;
    std::string message;
  };
  std::vector<Failure> failures_;
  std::size_t sampled_ = 0, warned_ = 0;
  std::optional<std::size_t> count_;
  bool counts_differ_ = false;
  double length_total_ = 0.0, length_min_ = 0.0, length_max_ = 0.0, max_abs_ = 0.0, max_rel_ = 0.0;
  std::string first_warning_;
};

void ManyRun::prepare(Slot& slot, std::size_t index, const Plan& plan) const {
  const PointData& data = set_.paths[index];
  try {
    slot.path.emplace(data, spec_.fit, 1);
    const Timing timing = timing_on(spec_, plan, slot.path->length() * static_cast<double>(spec_.laps));
    slot.path->visit([&](const auto& f) {
      constexpr int D = std::decay_t<decltype(f.spline)>::dimension;
      if (spec_.method.method == Method::paper) {
        if constexpr (D == 2) slot.sampler.emplace<PaperSampler>(spec_, plan, timing, f);
      } else {
        slot.sampler.emplace<WalkSampler<D>>(spec_, plan, timing, f);
      }
    });
    slot.count = timing.count;
  } catch (const Error& e) {
    slot.failed = true;
    slot.code = e.code();
    slot.message = located(data, set_.ids[index], e.what());
    slot.path.reset();
  }
}

double ManyRun::fill(const Slot& slot, unsigned part, std::size_t first, std::size_t n, ChunkColumns* columns,
                     std::size_t offset, std::size_t index) {
  return std::visit(
      [&](const auto& s) -> double {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, std::monostate>) return 0.0;
        else if constexpr (std::is_same_v<S, WalkSampler<3>>)
          return s.fill(scratch3_[part], first, n, columns, offset, index);
        else return s.fill(scratch2_[part], first, n, columns, offset, index);
      },
      slot.sampler);
}

/// The paths `window` (indices into the batch, whose first path is `base`), at most a chunk of
/// samples together, as one chunk: each worker a contiguous range of whole paths.
void ManyRun::sample_window(Slot* slots, std::size_t base, const std::vector<std::size_t>& window) {
  std::vector<std::size_t> offset(window.size() + 1, 0);
  for (std::size_t j = 0; j < window.size(); ++j) offset[j + 1] = offset[j] + slots[window[j]].count;
  const std::size_t rows = offset.back();
  if (keep_) chunk_.reserve(columns_, rows);
  const SampleChunk chunk = chunk_.chunk(rows_, rows);
  const std::vector<std::size_t> at =
      split(window.size(), pool_.size(), [&](std::size_t j) { return static_cast<double>(slots[window[j]].count); });
  pool_.run([&](unsigned part) {
    for (std::size_t j = at[part]; j < at[part + 1]; ++j) {
      Slot& slot = slots[window[j]];
      try {
        for (std::size_t first = 0; first < slot.count; first += placement_block) {
          const std::size_t n = std::min(placement_block, slot.count - first);
          slot.worst = std::max(slot.worst, fill(slot, part, first, n, keep_ ? &chunk_ : nullptr, offset[j] + first,
                                                 base + window[j]));
        }
      } catch (const Error& e) {
        slot.failed = true;
        slot.code = e.code();
        slot.message = located(set_.paths[base + window[j]], set_.ids[base + window[j]], e.what());
      }
    }
    if (keep_ && at[part] < at[part + 1])
      sink_.prepare(chunk.part(offset[at[part]], offset[at[part + 1]] - offset[at[part]]), part);
  });
  // A failure while placing is not a bad path but a computation that went wrong: it stops the
  // run whatever --on-error says (the rows of the window are made already).
  for (const std::size_t j : window)
    if (slots[j].failed) stop(slots[j]);
  if (keep_) sink_.consume(chunk);
  rows_ += rows;
}

/// A path of more than a chunk of samples: its chunks on all the workers, as run_sample does.
void ManyRun::sample_alone(Slot& slot, std::size_t index) {
  try {
    slot.worst = emit_chunks(
        slot.count, columns_, pool_, sink_, chunk_, rows_,
        [&](unsigned part, std::size_t first, std::size_t n, ChunkColumns* columns, std::size_t offset) {
          return fill(slot, part, first, n, columns, offset, index);
        },
        [](std::size_t) {});
  } catch (const Error& e) {
    slot.code = e.code();
    slot.message = located(set_.paths[index], set_.ids[index], e.what());
    stop(slot);
  }
  rows_ += slot.count;
}

void ManyRun::account(const Slot& slot, std::size_t index) {
  if (slot.failed) {
    failures_.push_back({index, slot.message});
    return;
  }
  const double length = slot.path->length();
  const SamplerReport r = std::visit(
      [&](const auto& s) -> SamplerReport {
        if constexpr (std::is_same_v<std::decay_t<decltype(s)>, std::monostate>) return {};
        else return s.report(slot.worst);
      },
      slot.sampler);
  if (sampled_ == 0) length_min_ = length_max_ = length;
  length_min_ = std::min(length_min_, length);
  length_max_ = std::max(length_max_, length);
  length_total_ += length;
  max_abs_ = std::max(max_abs_, r.max_abs_s_error);
  if (r.step > 0.0) max_rel_ = std::max(max_rel_, r.max_abs_s_error / r.step);
  if (r.warning && warned_++ == 0) first_warning_ = "path '" + set_.ids[index] + "': " + *r.warning;
  if (count_ && *count_ != slot.count) counts_differ_ = true;
  count_ = slot.count;
  ++sampled_;
}

nlohmann::json ManyRun::run() {
  const auto t0 = Clock::now();
  const std::vector<PointData>& paths = set_.paths;
  validate(spec_);
  if (paths.empty()) throw Error(ErrorCode::parse_error, "no paths (the input is empty)");
  if (set_.ids.size() != paths.size()) usage_error("run_many: every path needs an id");
  const int dimension = paths.front().dimension;
  for (std::size_t i = 1; i < paths.size(); ++i)
    if (paths[i].dimension != dimension)
      throw Error(ErrorCode::parse_error,
                  located(paths[i], set_.ids[i],
                          "has " + std::to_string(paths[i].dimension) + " coordinates, path '" + set_.ids.front() +
                              "' has " + std::to_string(dimension) + ": every path needs the same dimension"));
  if (spec_.method.method == Method::paper && dimension == 3)
    usage_error(paths.front().source + ": the paper's method (its implicit form, eq. (2), needs 2D; use --method "
                                       "exact) is defined for planar curves only; this input is 3D");
  columns_ = run_columns(spec_, dimension, true);
  const std::vector<Column> selection = output_columns(spec_, columns_);
  keep_ = sink_.wants_samples();
  pool_.run([&](unsigned part) { plans_[part].emplace(make_plan(spec_)); });
  // The sink starts after the first batch is fitted: a run that stops on a bad path early has
  // written nothing, not even a header, to a stream that cannot be taken back.
  bool started = false;
  const auto start = [&] {
    if (!started) sink_.start({selection, 0, pool_.size()});
    started = true;
  };

  for (std::size_t b0 = 0; b0 < paths.size();) {
    std::size_t b1 = b0, points = 0;
    while (b1 < paths.size() && b1 - b0 < batch_paths && (b1 == b0 || points + paths[b1].size() <= batch_points))
      points += paths[b1++].size();
    const std::size_t n = b1 - b0;
    const std::unique_ptr<Slot[]> slots(new Slot[n]);
    const std::vector<std::size_t> at =
        split(n, pool_.size(), [&](std::size_t j) { return static_cast<double>(paths[b0 + j].size()); });
    pool_.run([&](unsigned part) {
      for (std::size_t j = at[part]; j < at[part + 1]; ++j) prepare(slots[j], b0 + j, *plans_[part]);
    });
    if (spec_.on_error == OnError::stop)
      for (std::size_t j = 0; j < n; ++j)
        if (slots[j].failed) stop(slots[j]);

    start();
    std::vector<std::size_t> window;
    std::size_t window_samples = 0;
    const auto flush = [&] {
      if (!window.empty()) sample_window(slots.get(), b0, window);
      window.clear();
      window_samples = 0;
    };
    for (std::size_t j = 0; j < n; ++j) {
      Slot& slot = slots[j];
      if (slot.failed) continue;
      if (slot.count > chunk_samples) {
        flush();
        sample_alone(slot, b0 + j);
        continue;
      }
      if (window_samples + slot.count > chunk_samples) flush();
      window.push_back(j);
      window_samples += slot.count;
    }
    flush();
    for (std::size_t j = 0; j < n; ++j) account(slots[j], b0 + j);
    done_ = b1;
    sink_.progress(done_, paths.size(), "paths");
    b0 = b1;
  }
  return summary(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
}

nlohmann::json ManyRun::summary(double ms) const {
  const FitSpec& fit = spec_.fit;
  nlohmann::json j{{"input", set_.paths.front().source},
                   {"dimension", set_.paths.front().dimension},
                   {"curve", names::name_of(names::curves, fit.curve)},
                   {"end", names::name_of(names::ends, fit.end)},
                   {"extra", names::name_of(names::extras, fit.extra)}};
  if (fit.curve == Curve::natural) j["param"] = names::name_of(names::params, fit.param);
  if (fit.curve == Curve::catmull_rom || fit.curve == Curve::kochanek_bartels) j["alpha"] = fit.alpha;
  j["rule"] = rule_summary(spec_, *plans_.front());
  j["method"] = method_name(spec_.method.method);
  j["id"] = set_.id_name;
  j["paths"] = set_.paths.size();
  j["paths_sampled"] = sampled_;
  j["samples"] = rows_;
  j["failures"] = failures_.size();
  nlohmann::json failed = nlohmann::json::array();
  for (const Failure& f : failures_) failed.push_back({{"path", set_.ids[f.index]}, {"error", f.message}});
  j["failed"] = failed;
  j["count"] = count_ && !counts_differ_ ? nlohmann::json(*count_) : nlohmann::json(nullptr);
  j["length"] = {{"total", length_total_}, {"min", length_min_}, {"max", length_max_}};
  j["laps"] = spec_.laps;
  if (!spec_.spacing) {
    j["time"] = time_summary(spec_, plans_.front()->timing);
  } else if (spec_.fps || spec_.duration) {
    // --spacing: the fps or the duration given, the other one each path's.
    j["time"] = {{"kinematics", "from the rule's definition"}, {"per_path", spec_.fps ? "duration" : "fps"}};
    if (spec_.fps) j["time"]["fps"] = *spec_.fps;
    if (spec_.duration) j["time"]["duration"] = *spec_.duration;
  } else {
    j["time"] = nullptr;
  }
  j["max_abs_s_error"] = max_abs_;
  j["max_rel_step_error"] = max_rel_;
  j["threads"] = pool_.size();
  if (warned_ > 0)
    j["warnings"] = {std::to_string(warned_) + (warned_ == 1 ? " path" : " paths") + " warned; the first, " +
                     first_warning_};
  if (!failures_.empty() && spec_.on_error == OnError::skip)
    j["warnings"].push_back(std::to_string(failures_.size()) + " of " + std::to_string(set_.paths.size()) +
                            " paths failed and were left out (summary: failed)");
  j["timings_ms"] = {{"total", ms}};
  return j;
}

}  // namespace

bool many_paths(const InputSpec& input) {
  const auto ends = [&](const char* suffix) {
    const std::size_t n = std::char_traits<char>::length(suffix);
    return input.in.size() > n && input.in.compare(input.in.size() - n, n, suffix) == 0;
  };
  return !input.group_by.empty() || ends(".ndjson") || ends(".jsonl");
}

nlohmann::json run_many(const SampleSpec& spec, const PathSet& paths, SampleSink& sink) {
  ManyRun run(spec, paths, sink);
  return run.run();
}

}  // namespace splinepace::job
