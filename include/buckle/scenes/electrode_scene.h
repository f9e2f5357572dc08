// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/electrode_loads.h>
#include <buckle/core/scene.h>

namespace buckle
{
  /**
   * A scene loaded by electrodes (disc, annulus, strip): holds its own copy
   * of the loads, which a load parameter may change in strength through
   * set_electrode_loads(); the fringe band the mesh was planned for stays.
   */
  class ElectrodeScene : public Scene
  {
  public:
    const ElectrodeLoads *
    electrode_loads() const override
    {
      return &loads;
    }

    /** InputError if @p new_loads move or widen the fringe band. */
    void
    set_electrode_loads(const ElectrodeLoads &new_loads) override;

    /**
     * InputError unless the fringe band holds at least two elements after
     * @p global_refinements (band_elements coarse ones, halved per refinement).
     */
    void
    check_resolution(unsigned int global_refinements) const override;

    /** Take the loads of subsection 'Loads', parsed and checked by now. */
    void
    set_up() override
    {
      loads = given_loads;
    }

  protected:
    /** @p loads: those of subsection 'Loads', read when the scene is set up. */
    explicit ElectrodeScene(const ElectrodeLoads &loads)
      : given_loads(loads)
    {}

    const ElectrodeLoads &given_loads;
    ElectrodeLoads        loads;
    /** The fewest coarse elements across a fringe band, set by the mesh plan. */
    unsigned int band_elements = 0;
  };
} // namespace buckle
