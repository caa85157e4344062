// Campaign: the per-task wall-time limit.
#include "marsupial/campaign/campaign.hpp"

namespace marsupial::campaign {

double TaskWallTimeLimit(const Campaign& campaign, bool fly) {
  if (campaign.limits.wall_time_s > 0.0) return campaign.limits.wall_time_s;
  constexpr double kPlanMarginS = 120.0;
  constexpr double kFlightS = 1800.0;
  return 3.0 * campaign.time_limit_s + kPlanMarginS + (fly ? kFlightS : 0.0);
}

}  // namespace marsupial::campaign
