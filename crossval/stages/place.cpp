#include "crossval/stages/place.hpp"

namespace stiffx::crossval {

Wrench applied_wrench(const Case& c, const Placement& pl) {
  Wrench w = c.load.wrench;
  if (c.load.platform_mass > 0) {
    const Vec3 f = c.load.platform_mass * c.load.gravity;
    const Vec3 com = pl.T_base_platform.apply(c.load.platform_com);
    w.head<3>() += f;
    w.tail<3>() += (com - pl.reference_point).cross(f);
  }
  return w;
}

PoseRun place_pose(const Case& c, int pose_index, const RunOptions& opt) {
  return place_pose(c, c.poses.at(static_cast<std::size_t>(pose_index)), pose_index, opt);
}

PoseRun place_pose(const Case& c, const PoseSpec& spec, int index, const RunOptions& opt) {
  if (opt.progress) opt.report("solving pose '" + spec.name + "'");
  PoseRun pr;
  pr.index = index;
  for (ModelKind m : kModelKinds) pr.model(m).kind = m;
  pr.placement = solve_pose(c, spec);
  pr.load = applied_wrench(c, pr.placement);
  return pr;
}

}  // namespace stiffx::crossval
