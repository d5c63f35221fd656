#include "planners/dwa/dwa_core.h"

namespace povbench::dwa {

const ConfigTable<DwaConfig>& DwaConfig::Table() {
  using C = DwaConfig;
  static const ConfigTable<C> table =
      ConfigTable<C>()
          .Integer("v_samples", &C::v_samples, 1, 101,
                   "linear velocity samples across the window")
          .Integer("omega_samples", &C::omega_samples, 1, 201,
                   "angular velocity samples across the window")
          .Number("sim_time", &C::sim_time, 0.2, 10.0,
                  "s, how far ahead each arc is rolled out")
          .Number("sim_dt", &C::sim_dt, 0.01, 1.0, "s, roll-out time step")
          .Number("heading_weight", &C::heading_weight, 0.0, 100.0,
                  "alpha: weight of facing the goal at the arc's end")
          .Number("clearance_weight", &C::clearance_weight, 0.0, 100.0,
                  "beta: weight of the distance to obstacles on the arc")
          .Number("velocity_weight", &C::velocity_weight, 0.0, 100.0,
                  "gamma: weight of forward speed")
          .Number("clearance_cap", &C::clearance_cap, 0.1, 20.0,
                  "m: clearance counted when no obstacle is nearer")
          .Number("margin", &C::margin, 0.0, 1.0,
                  "m added around the footprint for contact")
          .Number("turn_rate", &C::turn_rate, 0.05, 1.0,
                  "fraction of omega_max when no arc is admissible")
          .List("critics", &C::critics, CriticNames(),
                "the critics scoring the admissible arcs, each weighted by "
                "its <name>_weight")
          .EchoOnlyWhenSet();
  return table;
}

}  // namespace povbench::dwa
