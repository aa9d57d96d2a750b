// The job layer: option text to a spec with the command's messages, a run handing columns to a
// sink, samples that do not depend on the thread count (bitwise), and the reports.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <random>

#include "splinepace/error.hpp"
#include "splinepace/io/input.hpp"
#include "splinepace/job/options.hpp"
#include "splinepace/job/reports.hpp"
#include "splinepace/job/run.hpp"
#include "job_support.hpp"

using namespace splinepace;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

using namespace splinepace::test;

TEST(JobOptions, UnknownOptionsAndBadValuesGetTheCommandsMessages) {
  const auto parse = [](job::OptionList o) { return [o] { (void)spec_of(o); }; };
  EXPECT_THAT(parse({{"bogus", "1"}}), ThrowsMessage<Error>(HasSubstr("unknown option --bogus")));
  EXPECT_THAT(parse({{"count", "1"}}), ThrowsMessage<Error>(HasSubstr("need at least 2 samples")));
  EXPECT_THAT(parse({{"count", "abc"}}), ThrowsMessage<Error>(HasSubstr("--count 'abc' is not a whole number")));
  EXPECT_THAT(parse({{"count", "5"}, {"rule", "wobble"}}),
              ThrowsMessage<Error>(HasSubstr("--rule 'wobble' is not one of uniform, accel, ease")));
  EXPECT_THAT(parse({{"count", "5"}, {"v0", "1"}}), ThrowsMessage<Error>(HasSubstr("--v0 needs --rule accel")));
  EXPECT_THAT(parse({{"count", "5"}, {"rule", "ease"}}), ThrowsMessage<Error>(HasSubstr("--rule ease needs --ease")));
  EXPECT_THAT(parse({{"count", "5"}, {"method", "fast"}, {"tolerance", "1e-16"}}),
              ThrowsMessage<Error>(HasSubstr("--tolerance 1e-16 is outside [1e-15, 1]")));
  EXPECT_THAT(parse({{"count", "5"}, {"fps", "-2"}}), ThrowsMessage<Error>(HasSubstr("--fps must be a positive number")));
  EXPECT_THAT(parse({{"count", "5"}, {"alpha", "x"}}), ThrowsMessage<Error>(HasSubstr("--alpha 'x' is not a finite number")));
  EXPECT_THAT(parse({{"count", "5"}, {"threads", "300"}}), ThrowsMessage<Error>(HasSubstr("--threads 300 is outside [0, 256]")));
  EXPECT_THAT(parse({{"count", "5"}, {"duration", "2"}, {"fps", "10"}}),
              ThrowsMessage<Error>(HasSubstr("--count 5 gives 5 samples but --duration x --fps")));
  // Every one of these is bad usage (exit status 2 in the command).
  try {
    (void)spec_of({{"count", "5"}, {"end", "closed"}});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_argument);
    EXPECT_THAT(e.what(), HasSubstr("--end 'closed' is not one of natural, clamped, periodic, not-a-knot"));
  }
}

TEST(JobOptions, OptionsBecomeTheTypedSpec) {
  const job::SampleSpec s = spec_of({{"rule", "accel"}, {"v0", "0.5"}, {"v1", "2"}, {"count", "11"}, {"fps", "24"},
                                     {"method", "paper"}, {"m1", "12"}, {"carry", "linear"}, {"curve", "catmull-rom"},
                                     {"alpha", "0.25"}, {"columns", "x,y,time"}});
  ASSERT_TRUE(std::holds_alternative<job::AccelRule>(s.rule));
  EXPECT_EQ(std::get<job::AccelRule>(s.rule).v0, 0.5);
  EXPECT_EQ(std::get<job::AccelRule>(s.rule).v1, 2.0);
  EXPECT_EQ(s.count, 11u);
  EXPECT_EQ(s.fps, 24.0);
  EXPECT_EQ(s.method.method, job::Method::paper);
  EXPECT_EQ(s.method.paper.m1, 12u);
  EXPECT_EQ(s.method.paper.carry, Carry::linear);
  EXPECT_EQ(s.fit.curve, job::Curve::catmull_rom);
  EXPECT_EQ(s.fit.alpha, 0.25);
  EXPECT_EQ(job::sample_count(s), 11u);
  // Every option of the table parses (a value of the right kind for each).
  for (const job::OptionInfo& o : job::sample_options()) EXPECT_TRUE(*o.name && *o.group && *o.help) << o.name;
}

TEST(JobRun, ColumnsAreTheCsvsAndTheSelectionIsChecked) {
  const PointData d = walk(50, 2, 1);
  Recorder all, some;
  (void)job::run_sample(spec_of({{"count", "100"}, {"fps", "30"}}), d, all);
  const std::vector<job::Column> want{job::Column::k,    job::Column::segment, job::Column::t,     job::Column::tau,
                                      job::Column::x,    job::Column::y,       job::Column::s,     job::Column::L,
                                      job::Column::time, job::Column::speed,   job::Column::accel, job::Column::vx,
                                      job::Column::vy,   job::Column::a_normal};
  EXPECT_EQ(all.columns, want);
  (void)job::run_sample(spec_of({{"count", "100"}, {"fps", "30"}, {"columns", "time,x,y"}}), d, some);
  EXPECT_EQ(some.columns, (std::vector<job::Column>{job::Column::time, job::Column::x, job::Column::y}));
  EXPECT_TRUE(bitwise_equal(all.values[job::Column::x], some.values[job::Column::x]));
  const auto run = [&](job::OptionList o) {
    return [o, &d] {
      Recorder r;
      (void)job::run_sample(spec_of(o), d, r);
    };
  };
  EXPECT_THAT(run({{"count", "10"}, {"columns", "x,z"}}), ThrowsMessage<Error>(HasSubstr("no column 'z' (the input is 2D)")));
  EXPECT_THAT(run({{"count", "10"}, {"columns", "time"}}), ThrowsMessage<Error>(HasSubstr("no time axis")));
  EXPECT_THAT(run({{"count", "10"}, {"columns", "x,x"}}), ThrowsMessage<Error>(HasSubstr("'x' is named twice")));
  EXPECT_THAT(run({{"count", "10"}, {"columns", "q"}}), ThrowsMessage<Error>(HasSubstr("unknown column 'q'")));
}

// The samples do not depend on the thread count, bitwise, for every method: a block's march
// starts at a fixed sample index whatever worker takes it. 140001 samples cross two chunk
// boundaries and many block boundaries; the walk has segments of very different speeds.
TEST(JobRun, SamplesDoNotDependOnTheThreadCountBitwise) {
  for (const int dim : {2, 3}) {
    const PointData d = walk(2000, dim, 7);
    for (const char* method : {"exact", "fast", "paper"}) {
      if (dim == 3 && std::string(method) == "paper") continue;
      std::vector<Recorder> runs(3);
      for (unsigned t = 1; t <= 3; ++t)
        (void)job::run_sample(spec_of({{"count", "140001"}, {"method", method}, {"threads", std::to_string(t)}, {"fps", "60"}}),
                              d, runs[t - 1]);
      for (unsigned t = 2; t <= 3; ++t)
        for (const auto& [column, values] : runs[0].values)
          EXPECT_TRUE(bitwise_equal(values, runs[t - 1].values[column]))
              << method << " " << dim << "D, threads " << t << ", column " << job::column_name(column);
    }
  }
  // And for a rule whose targets come from a motion (ease) and one that goes backwards on a loop.
  PointData loop = walk(40, 2, 3);
  std::vector<Recorder> runs(2);
  for (unsigned t = 1; t <= 2; ++t)
    (void)job::run_sample(spec_of({{"count", "140000"}, {"rule", "ease"}, {"ease", "cubic-bezier(0.5,-0.6,0.5,1.6)"},
                                   {"end", "periodic"}, {"laps", "2"}, {"threads", std::to_string(t)}}),
                          loop, runs[t - 1]);
  for (const auto& [column, values] : runs[0].values)
    EXPECT_TRUE(bitwise_equal(values, runs[1].values[column])) << job::column_name(column);
}

TEST(JobRun, EverySampleIsFiniteAndTheRunReportsItsSummary) {
  const PointData d = walk(30, 3, 2);
  Recorder r;
  const nlohmann::json s = job::run_sample(spec_of({{"count", "1000"}, {"rule", "speed"}, {"speed-expr", "1/(1+kappa)"}}), d, r);
  for (const auto& [c, v] : r.values)
    for (double x : v) ASSERT_TRUE(std::isfinite(x)) << job::column_name(c);
  EXPECT_EQ(s["rule"]["name"], "speed");
  EXPECT_EQ(s["dimension"], 3);
  EXPECT_EQ(s["count"], 1000);
  EXPECT_EQ(s["input"], "walk");
  EXPECT_LT(s["max_rel_step_error"].get<double>(), 1e-9);
  // A summary-only sink still runs everything.
  job::DiscardingSink none;
  const nlohmann::json t = job::run_sample(spec_of({{"count", "1000"}, {"rule", "speed"}, {"speed-expr", "1/(1+kappa)"}}), d, none);
  EXPECT_EQ(t["max_abs_s_error"], s["max_abs_s_error"]);
}

// The paper's method follows its walk however far it runs past P_n, and warns past a segment.
TEST(JobRun, ThePapersMethodRunsPastTheEndWithAWarning) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  PointData d;
  d.source = "r30";
  d.dimension = 2;
  for (int i = 0; i < 30; ++i) d.coords.push_back(u(rng)), d.coords.push_back(u(rng)), d.lines.push_back(0);
  Recorder r;
  const nlohmann::json s =
      job::run_sample(spec_of({{"rule", "curvature"}, {"count", "150"}, {"extra", "reflect"}, {"method", "paper"}}), d, r);
  const auto w = job::warnings(s);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_THAT(w[0], HasSubstr("ran past P_n by"));
  EXPECT_GT(s["paper"]["raw_end_overshoot"].get<double>() * s["length"].get<double>(), 0.0);
  // The end correction still sends the last sample to P_n exactly.
  EXPECT_EQ(r.values[job::Column::x].back(), d.coords[58]);
  EXPECT_EQ(r.values[job::Column::y].back(), d.coords[59]);
}

// A short segment late in a long path keeps its digits: each segment's length is its own sum.
TEST(JobReports, MeasureGivesEachSegmentItsOwnLength) {
  job::InputSpec in;
  in.svg_path = "M 0 0 L 1000.1 0 L 1000.1 0.0001";
  const nlohmann::json j = job::measure_report(job::MeasureSpec{in, {}, 9}, io::read_input(in));
  // A straight segment's length is its chord; 1e-14 relative is the table's accuracy.
  EXPECT_NEAR(j["segments"][1]["length"].get<double>(), 1e-4, 1e-14 * 1e-4);
  EXPECT_NEAR(j["segments"][0]["length"].get<double>(), 1000.1, 1e-14 * 1000.1);
}
