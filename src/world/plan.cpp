// Plan and run values (see plan.h).
#include "world/plan.h"

namespace asip {

double PathLength(const std::vector<Vec3>& path) {
  double len = 0.0;
  for (size_t i = 1; i < path.size(); ++i) len += (path[i] - path[i - 1]).norm();
  return len;
}

}  // namespace asip
