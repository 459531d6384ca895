// The two-link arm's cases, in the order the lecture rules them out: off the plane, outside, in the hole, on an edge.
#include "ikplay/two_link_solution_count.hpp"

#include <cmath>

#include "ikplay/enum_names.hpp"

namespace ikplay {

namespace {

constexpr std::pair<TwoLinkCase, const char*> kCaseNames[] = {
    {TwoLinkCase::OffPlane, "off-plane"},
    {TwoLinkCase::Outside, "outside"},
    {TwoLinkCase::InHole, "in-hole"},
    {TwoLinkCase::OuterBoundary, "outer-boundary"},
    {TwoLinkCase::InnerBoundary, "inner-boundary"},
    {TwoLinkCase::Inside, "inside"},
    {TwoLinkCase::AtShoulder, "at-shoulder"},
};

}  // namespace

const char* twoLinkCaseName(TwoLinkCase where) { return enumName(kCaseNames, where); }

TwoLinkSolutionCount countTwoLinkSolutions(const TwoLinkArm& arm, const glm::dvec3& target) {
  TwoLinkSolutionCount result;
  const glm::dvec3 offset = target - arm.origin;
  result.height = glm::dot(offset, arm.axis);
  result.radius = glm::length(offset - arm.axis * result.height);
  result.inner = std::abs(arm.l1 - arm.l2);
  result.outer = arm.l1 + arm.l2;
  result.solution = solveTwoLinkArm(arm, target);
  const double slack = kTwoLinkSlack * result.outer;
  const double r = result.radius;
  if (std::abs(result.height) > slack) {
    result.where = TwoLinkCase::OffPlane;
  } else if (r > result.outer + slack) {
    result.where = TwoLinkCase::Outside;
  } else if (r < result.inner - slack) {
    result.where = TwoLinkCase::InHole;
  } else if (result.inner <= slack && r <= slack) {
    result.where = TwoLinkCase::AtShoulder;
  } else if (r >= result.outer - slack) {
    result.where = TwoLinkCase::OuterBoundary;
  } else if (r <= result.inner + slack) {
    result.where = TwoLinkCase::InnerBoundary;
  } else {
    result.where = TwoLinkCase::Inside;
  }
  switch (result.where) {
    case TwoLinkCase::OffPlane:
    case TwoLinkCase::Outside:
    case TwoLinkCase::InHole:
      result.count = 0;
      break;
    case TwoLinkCase::OuterBoundary:
    case TwoLinkCase::InnerBoundary:
      result.count = 1;
      break;
    case TwoLinkCase::Inside:
      result.count = 2;
      break;
    case TwoLinkCase::AtShoulder:
      result.count = -1;
      break;
  }
  return result;
}

}  // namespace ikplay
