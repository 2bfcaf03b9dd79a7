// Simulated time: seconds since the start of a simulation, as a double.
//   trussmorph::engine::Time t = sim.now() + 0.25;   // a quarter of a second later
//   sim.scheduleAt(t, [] { ... });
#pragma once

namespace trussmorph::engine {

using Time = double;

}  // namespace trussmorph::engine
