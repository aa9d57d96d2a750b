// The speed rule's features file: a CSV with a column s (fractions 0..1 of the path length,
// strictly increasing) and named feature columns (input_data.hpp's FeatureTable).
#pragma once

#include <string>
#include <vector>

#include "splinepace/input_data.hpp"
#include "splinepace/io/csv.hpp"

namespace splinepace::io {

/// @throws Error (parse_error) "FILE:LINE: ..." for no header, no s column, s outside [0, 1]
///         or not strictly increasing, a feature named like a built-in variable, no rows.
FeatureTable features_from_csv(const CsvTable& table);
FeatureTable read_features(const std::string& path);
/// Named columns given in memory (Python's dict, a JavaScript object), checked as a file's rows
/// would be, row r named "SOURCE:r+1".
/// @throws Error as features_from_csv, and (invalid_argument) for columns of different lengths or
///         values that are not finite.
FeatureTable features_from_columns(const std::string& source, const std::vector<std::string>& names,
                                   const std::vector<std::vector<double>>& columns);

}  // namespace splinepace::io
