// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/parameters.h>
#include <buckle/scenes/electrode_scene.h>

namespace buckle
{
  void
  ElectrodeScene::set_electrode_loads(const ElectrodeLoads &new_loads)
  {
    ParameterTools::require(new_loads.fringe_width == loads.fringe_width &&
                              new_loads.placement == loads.placement,
                            "Loads",
                            "Fringe width",
                            "a followed load parameter cannot change the fringe band "
                            "the mesh was built for");
    loads = new_loads;
  }
} // namespace buckle
