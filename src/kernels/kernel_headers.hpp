// Everything kernels.inl uses, included by each target's file before its target pragma, so that
// the inline functions of these headers are compiled for the default target. Internal.
#pragma once

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstddef>

#include "kernels.hpp"
#include "splinepace/arc_length.hpp"
#include "splinepace/cubic_spline.hpp"
#include "splinepace/fast_placement.hpp"
#include "splinepace/placement.hpp"
#include "splinepace/vec.hpp"
