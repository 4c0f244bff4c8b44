// SPDX-License-Identifier: MIT
// The World behind globalswarm.World, with what render_frame() needs to draw it as the CLI does.
#pragma once

#include <memory>
#include <optional>

#include "bindings.h"
#include "core/world.h"
#include "render/run_scene.h"

namespace gs::python {

struct WorldHandle {
  WorldHandle(py::object scenario, const ScenarioHandle& h, std::optional<unsigned long long> seed);

  /// Feeds the current state to the trails as a live run's frames do (every trail_every_steps).
  void add_trail();

  py::object scenario_obj;  ///< the globalswarm.Scenario it was made from
  std::unique_ptr<World> world;
  render::SceneGeometry geometry;
  render::Trails trails;
};

}  // namespace gs::python
