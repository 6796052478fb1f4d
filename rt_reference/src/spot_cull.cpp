#include "truelight/rt_reference/spot_cull.hpp"

namespace truelight::rt {

bool spotMayReachBall(const glm::dvec3& apex, const glm::dvec3& axis, double k,
                      const glm::dvec3& centre, double radius) {
  return SpotBallTest(apex, axis, k).mayReach(centre, radius);
}

}  // namespace truelight::rt
