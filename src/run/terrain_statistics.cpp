#include "hopsim/run/terrain_statistics.hpp"

namespace hopsim {

void TerrainStatistics::on_step(const Simulation& sim) {
  const Terrain* terrain = sim.terrain();
  if (!terrain) return;
  const Estimate& e = sim.estimate();
  const RobotSpec& spec = sim.spec();
  BodyPoses poses;
  bool posed = false;
  for (int leg = 0; leg < e.leg_count; ++leg) {
    if (!e.legs[leg].edge.touchdown) continue;
    if (!posed) {
      poses = sim.poses();
      posed = true;
    }
    const Vec3 foot =
        spec.foot_tip(poses.poses[static_cast<size_t>(body_index(sim.bodies(), BodyRole::Slider, leg))]);
    ++touchdowns_;
    if (terrain->in_gap(foot[0])) ++touchdowns_in_gaps_;
  }
}

void TerrainStatistics::add_to(Summary& summary, const Simulation& sim) const {
  const Terrain* terrain = sim.terrain();
  if (!terrain) return;
  summary.set("terrain", terrain->spec().source);
  summary.set("x_end_m", sim.estimate().position[0]);
  summary.set("ground_end_m", sim.estimate().ground_height);
  summary.set("touchdowns", touchdowns_);
  summary.set("touchdowns_in_gaps", touchdowns_in_gaps_);
}

}  // namespace hopsim
