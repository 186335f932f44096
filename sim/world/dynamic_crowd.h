#pragma once
// A generated crowd of moving objects (world.dynamic_objects_random): cars and trucks in the
// lanes of the layout's streets, pedestrians on the pavements, each going back and forth along
// its whole street at a drawn speed from a drawn start. The draws come from their own stream
// (RandomStream::DynamicObjects of the run seed), so every MC run sees a different crowd and no
// other stream changes.
//
// Lanes are a quarter of the street width either side of the centreline the routes follow, so
// a car in its lane never overlaps the ego vehicle driving along a street; at crossings (grid
// worlds) and in worlds without streets (open field: random straight paths) an object can
// pass through the ego vehicle, which it does not collide with (dynamic_objects.h).
#include <cstdint>
#include <string>
#include <vector>

#include "sim/world/dynamic_objects.h"
#include "sim/world/world_layout.h"

namespace winta::sim {

// The crowd of `options` (dynamic_objects.h) in `layout`. Car 4.5 x 1.8 x 1.5 m, truck 10 x 2.5 x 3.5 m, pedestrian 0.5 m diameter x 1.75 m.
std::vector<DynamicObjectOptions> generate_crowd(const WorldLayout& layout, const DynamicCrowdOptions& options,
                                                 std::uint64_t run_seed);

// The explicit objects followed by the generated crowd of the run.
std::vector<DynamicObject> dynamic_objects_for_run(const std::vector<DynamicObjectOptions>& explicit_objects,
                                                   const DynamicCrowdOptions& crowd, const WorldLayout& layout,
                                                   std::uint64_t run_seed);

}  // namespace winta::sim
