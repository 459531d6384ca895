// The one singular value decomposition the core uses, Eigen's JacobiSVD of a dynamic double matrix, compiled once
// (svd.cpp): the five files that decompose a Jacobian each compiled their own copy of it, which made them the slowest
// files of every build (native, WebAssembly, sanitizer). Include this wherever a JacobiSVD<MatrixXd> is made.
#pragma once

#include <Eigen/Dense>

extern template class Eigen::JacobiSVD<Eigen::MatrixXd>;
