// `splinepace figures` (the paper's figures from the bundled figure-eight) and
// `splinepace demo` (the figures, the animation and a summary table).
#pragma once

#include <string>

namespace splinepace::cli {

/// The bundled figure-eight (examples/figure8.csv, compiled in).
extern const char* const figure8_csv;

/// Writes fig1, fig3, fig4, fig5, fig6, errors (.svg and .csv) and anim.svg into `dir`
/// (created if missing). Returns the summary table as text.
std::string write_figures(const std::string& dir, double fps);

}  // namespace splinepace::cli
