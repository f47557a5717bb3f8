#pragma once
/// \file Fills a plain SceneView from a Simulator (the only place that knows both the world and the drawing).
#include "render/scene_view.hpp"
#include "src/sim/simulator.hpp"

namespace hw {

/// The colour of vehicle v (distinct hues spread by the golden angle; the same in every frame).
Rgba vehicle_color(int v);

/// The platform view of the simulator's current state: blocked and reserved cells, each vehicle's remaining
/// published trajectory (from its position on), targets, vehicles and a two-line text overlay.
SceneView build_scene(const Simulator& sim);

}  // namespace hw
