// smap volume: plain-text point files for evaluating maps from the command line.
//
// An .xyz file holds one point per line as "x y z" (whitespace-separated; blank lines and
// '#' comments ignored). Mapped files use the same layout, optionally followed on each line by
// the nine entries of the Jacobian, row-major (d f_0/dx d f_0/dy d f_0/dz d f_1/dx ...).
// Numbers are written in the shortest form that reads back to the same double.
#pragma once

#include "volume/harmonic_field.h"

#include <string>

namespace smap::volume {

// Throws SMAP_ERROR_PARSE (with the line) for a line that is not three numbers.
PointMatrix parse_xyz(const std::string& text);
PointMatrix read_xyz(const std::string& path);

// values: one row per point (3 columns); with an evaluation that has Jacobians and
// with_jacobians, nine more numbers per line.
std::string format_xyz(const Eigen::MatrixXd& values, const FieldEvaluation* jacobians = nullptr);
void write_xyz(const std::string& path, const Eigen::MatrixXd& values, const FieldEvaluation* jacobians = nullptr);

}  // namespace smap::volume
