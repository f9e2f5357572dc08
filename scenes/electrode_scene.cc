// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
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

  void
  ElectrodeScene::check_resolution(const unsigned int global_refinements) const
  {
    if (loads.tau_t == 0)
      return;
    const unsigned int across = band_elements << global_refinements;
    ParameterTools::require(across >= 2,
                            "Loads",
                            "Fringe width",
                            "the fringe band holds " + std::to_string(across) +
                              " element(s) at the final resolution; it needs at least "
                              "two (raise '" +
                              subsection() +
                              "/Elements across fringe band' or the global refinements)");
  }
} // namespace buckle
