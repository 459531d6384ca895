// The explicit instantiation that svd.hpp's extern declaration refers to.
#include "ikplay/svd.hpp"

template class Eigen::JacobiSVD<Eigen::MatrixXd>;
