// The kernel table: one entry per target (kernels.hpp), each compiled from kernels.inl.
// Internal to the library.
#pragma once

#include <cstddef>

#include "splinepace/arc_length.hpp"
#include "splinepace/placement.hpp"

namespace splinepace::kernels {

/// One piece of the fast method's inverse, as its batch placement needs it.
template <int D>
struct FastPiece {
  const Segment<D>* segment;
  std::size_t segment_index;
  double knot;        ///< tau at the segment's start
  double mid, inv_half;
  double lo, hi;      ///< the piece's parameter range
  const double* coeff;  ///< fast_inverse_terms coefficients in u = (s - mid) inv_half
};

/// The exact method's batch for a block of at most max_block increasing targets inside the path
/// (placement.cpp); marks in `redo` the samples it cannot vouch for, which the caller places with
/// ExactPlacer.
template <int D>
using BlockKernel = void (*)(const ArcLengthTable<D>& table, const double* targets, std::size_t count, Sample<D>* out,
                             bool* redo);
/// The fast method's placement of targets in one piece (s in the results is the target).
template <int D>
using FastPieceKernel = void (*)(const FastPiece<D>& piece, const double* targets, std::size_t count, Sample<D>* out);

/// The fast method's placement of one target in a piece: the same arithmetic as FastPieceKernel
/// (so the same bits), without its block loop.
template <int D>
using FastOneKernel = Sample<D> (*)(const FastPiece<D>& piece, double target);

/// The most targets a block kernel takes; a panel's run of targets is placed in pieces of at most
/// max_panel_block.
inline constexpr std::size_t max_block = 4096;
inline constexpr std::size_t max_panel_block = 256;

struct Table {
  const char* name;
  BlockKernel<2> block2;
  BlockKernel<3> block3;
  FastPieceKernel<2> fast2;
  FastPieceKernel<3> fast3;
  FastOneKernel<2> one2;
  FastOneKernel<3> one3;

  template <int D>
  BlockKernel<D> block() const {
    if constexpr (D == 2) return block2;
    else return block3;
  }
  template <int D>
  FastPieceKernel<D> fast() const {
    if constexpr (D == 2) return fast2;
    else return fast3;
  }
  template <int D>
  FastOneKernel<D> one() const {
    if constexpr (D == 2) return one2;
    else return one3;
  }
};

extern const Table baseline;
extern const Table avx2;    // x86-64 only
extern const Table avx512;  // x86-64 only

/// The table in use (kernels.hpp: active_kernel()).
const Table& active();

}  // namespace splinepace::kernels
