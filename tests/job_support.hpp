// What the job layer's tests share: a sink that records every column, random walks as input,
// option text to a spec, bitwise comparison.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <random>
#include <vector>

#include "splinepace/io/input.hpp"
#include "splinepace/job/options.hpp"
#include "splinepace/job/run.hpp"

namespace splinepace::test {

/// Every column of every sample, as given to the sink.
class Recorder final : public job::SampleSink {
 public:
  void start(const job::SampleLayout& layout) override {
    columns.assign(layout.columns.begin(), layout.columns.end());
    count = layout.count;
  }
  void consume(const job::SampleChunk& c) override {
    EXPECT_EQ(c.first, next) << "chunks in order, none missing";
    next += c.size;
    for (std::size_t i = 0; i < job::column_count; ++i)
      if (c.data[i]) values[static_cast<job::Column>(i)].insert(values[static_cast<job::Column>(i)].end(), c.data[i], c.data[i] + c.size);
  }
  std::vector<job::Column> columns;
  std::size_t count = 0, next = 0;
  std::map<job::Column, std::vector<double>> values;
};

inline PointData walk(std::size_t n, int dimension, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  PointData d;
  d.source = "walk";
  d.dimension = dimension;
  std::vector<double> p(static_cast<std::size_t>(dimension), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < dimension; ++c) p[static_cast<std::size_t>(c)] += (c == 0 ? 1.5 : 0.0) + step(rng);
    d.coords.insert(d.coords.end(), p.begin(), p.end());
    d.lines.push_back(i + 2);
  }
  return d;
}

/// `many`: options for a run over many paths (--on-error applies).
inline job::SampleSpec spec_of(const job::OptionList& options, bool many = false) {
  job::OptionInputs inputs = io::file_readers();
  inputs.many_paths = many;
  return job::parse_sample_options(options, inputs);
}

inline bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}


}  // namespace splinepace::test
