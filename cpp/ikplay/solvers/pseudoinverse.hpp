// Pseudoinverse steps: the lecture's LU route (J^-1, or J^T (J J^T)^-1 for a redundant J) and the SVD variant, and
// the null-space projection (I - J+ J) z of the lecture's control expression.
#pragma once

#include <Eigen/Dense>

namespace ikplay {

// Square J: J^-1 e. Redundant J (fewer rows than joints): solves (J J^T) beta = e by LU, dq = J^T beta.
// Over-determined J: (J^T J)^-1 J^T e. Returns false when the matrix LU factors is singular (relative pivot below
// `cutoff`, squared for the J J^T and J^T J forms whose singular values are squares).
bool pseudoinverseStepLu(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error, double cutoff,
                         Eigen::VectorXd& step);

// J+ e from the SVD, dropping singular values below cutoff * sigma_max: always defined, minimum norm.
void pseudoinverseStepSvd(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error, double cutoff,
                          Eigen::VectorXd& step);

// (I - J+ J) z with J+ from the SVD (same cutoff): the part of z that does not move the goals.
Eigen::VectorXd nullspaceProjection(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& z, double cutoff);

}  // namespace ikplay
