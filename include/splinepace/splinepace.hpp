// Umbrella header: everything in the splinepace core library.
#pragma once

#include "splinepace/arc_length.hpp"
#include "splinepace/cubic_spline.hpp"
#include "splinepace/curvature_rule.hpp"
#include "splinepace/easing.hpp"
#include "splinepace/error.hpp"
#include "splinepace/fast_placement.hpp"
#include "splinepace/implicit.hpp"
#include "splinepace/interpolants.hpp"
#include "splinepace/measures.hpp"
#include "splinepace/motion.hpp"
#include "splinepace/paper_method.hpp"
#include "splinepace/path_integral.hpp"
#include "splinepace/placement.hpp"
#include "splinepace/rules.hpp"
#include "splinepace/vec.hpp"
#include "splinepace/version.hpp"
