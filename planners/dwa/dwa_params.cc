#include "planners/dwa/dwa_core.h"

namespace povbench::dwa {

const ConfigTable<DwaConfig>& DwaConfig::Table() {
  using C = DwaConfig;
  static const ConfigTable<C> table = [] {
    ConfigTable<C> t;
    t.Integer("v_samples", &C::v_samples, 1, 101,
              "linear velocity samples across the window")
        .Integer("omega_samples", &C::omega_samples, 1, 201,
                 "angular velocity samples across the window")
        .Number("sim_time", &C::sim_time, 0.2, 10.0,
                "s, how far ahead each arc is rolled out")
        .Number("sim_dt", &C::sim_dt, 0.01, 1.0, "s, roll-out time step");
    // heading_weight, clearance_weight, velocity_weight: from the critics'
    // table, the one list of them.
    motion::DeclareWeights(CriticTable(), &t);
    t.Number("clearance_cap", &C::clearance_cap, 0.1, 20.0,
             "m: clearance counted when no obstacle is nearer")
        .Number("margin", &C::margin, 0.0, 1.0,
                "m added around the footprint for contact")
        .Number("turn_rate", &C::turn_rate, 0.05, 1.0,
                "fraction of omega_max when no arc is admissible")
        .List("critics", &C::critics, CriticNames(),
              "the critics scoring the admissible arcs, each weighted by "
              "its <name>_weight")
        .EchoOnlyWhenSet();
    return t;
  }();
  return table;
}

}  // namespace povbench::dwa
