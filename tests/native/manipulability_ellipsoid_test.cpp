// The manipulability ellipsoid against an independent eigen-decomposition of J_v J_v^T: radii are the singular values
// of J_v, axes an orthonormal right-handed basis of its eigenvectors; and the two-link arm's closed form.
#include "ikplay/manipulability_ellipsoid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/jacobian.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

void expectOrthonormalRightHanded(const glm::dmat3& axes) {
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(glm::dot(axes[a], axes[b]), a == b ? 1.0 : 0.0, 1e-12);
  }
  EXPECT_NEAR(glm::determinant(axes), 1.0, 1e-12);
}

TEST(ManipulabilityEllipsoid, RadiiAreTheSingularValuesAndAxesTheEigenvectorsOfJJt) {
  std::mt19937 random(11);
  std::normal_distribution<double> normal;
  for (int dof = 1; dof <= 8; ++dof) {
    Eigen::MatrixXd j(3, dof);
    for (int i = 0; i < j.size(); ++i) j.data()[i] = normal(random);
    const ManipulabilityEllipsoid e = manipulabilityEllipsoid(j);
    // The oracle: eigenvalues of the symmetric J J^T (ascending), whose square roots are the singular values.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(j * j.transpose());
    const Eigen::Matrix3d jjt = j * j.transpose();
    // Compared as squares: the eigenvalues carry an absolute rounding error, which a square root would blow up at 0.
    const double scale = 1.0 + eigen.eigenvalues()[2];
    for (int k = 0; k < 3; ++k) {
      const double lambda = eigen.eigenvalues()[2 - k];
      EXPECT_NEAR(e.radii[k] * e.radii[k], lambda, 1e-12 * scale) << dof << " joints, radius " << k;
      const Eigen::Vector3d axis(e.axes[k].x, e.axes[k].y, e.axes[k].z);
      EXPECT_NEAR((jjt * axis - lambda * axis).norm(), 0.0, 1e-12 * scale) << dof << " joints, axis " << k;
    }
    expectOrthonormalRightHanded(e.axes);
  }
}

TEST(ManipulabilityEllipsoid, ThePlanarTwoLinkArmIsFlatWithAreaL1L2SinTheta2) {
  const Model model = fixtures::planarArm({1.0, 0.7});
  for (double elbow : {0.3, 1.2, 2.5}) {
    KinematicsData data;
    forwardKinematics(model, {0.4, elbow}, data);
    const ManipulabilityEllipsoid e = manipulabilityEllipsoid(effectorJacobian(model, data, 0).topRows(3));
    EXPECT_NEAR(e.radii[0] * e.radii[1], 0.7 * std::abs(std::sin(elbow)), 1e-12);
    EXPECT_NEAR(e.radii[2], 0.0, 1e-15) << "no velocity out of the plane";
    EXPECT_NEAR(std::abs(e.axes[2].z), 1.0, 1e-12) << "the flat axis is the plane's normal";
    expectOrthonormalRightHanded(e.axes);
  }
}

TEST(ManipulabilityEllipsoid, AStretchedArmIsASegmentAndNoJointsAPoint) {
  const Model model = fixtures::planarArm({1.0, 0.7});
  KinematicsData data;
  forwardKinematics(model, {0.0, 0.0}, data);
  const ManipulabilityEllipsoid stretched = manipulabilityEllipsoid(effectorJacobian(model, data, 0).topRows(3));
  EXPECT_NEAR(stretched.radii[0], std::sqrt(1.7 * 1.7 + 0.7 * 0.7), 1e-12) << "only along y";
  EXPECT_NEAR(stretched.radii[1], 0.0, 1e-12);
  EXPECT_NEAR(std::abs(stretched.axes[0].y), 1.0, 1e-12);
  const ManipulabilityEllipsoid none = manipulabilityEllipsoid(Eigen::MatrixXd(3, 0));
  EXPECT_EQ(none.radii, glm::dvec3(0.0));
  expectOrthonormalRightHanded(none.axes);
}

}  // namespace
}  // namespace ikplay
