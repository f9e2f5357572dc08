// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/parameter_tools.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <string>

namespace buckle
{
  /**
   * The model's electrostatic and gravity loads, all dead loads in the
   * reference frame: a normal pressure tau_n on both electrode faces, a
   * tangential fringing traction tau_t in a band of width s0 along the
   * electrode edge (pointing along the in-plane outward normal of the active
   * region), and gravity -rho_g e_z. The fringing strength is given by two of
   * (tau_t, kappa, s0) with kappa = (s0/D0)(tau_t/tau_n); the third follows.
   * Knows nothing of the electrode's shape: a scene supplies the signed
   * distance to the electrode edge and the outward normal there.
   */
  class ElectrodeLoads
  {
  public:
    enum class FringePlacement
    {
      centred,
      inside,
      outside
    };

    /** Declare subsection 'Loads', each entry bound to its member. */
    void
    add_parameters(dealii::ParameterHandler &prm);

    /**
     * After parsing: check the loads (InputError) and derive the one of
     * tau_t, kappa and s0 not given.
     */
    void
    check();

    /** Body force per unit reference volume at full load. */
    dealii::Tensor<1, 3>
    body_force() const;

    /**
     * Traction at full load at a point of the top (@p top_face true, outward
     * normal +e_z) or bottom face, whose signed distance to the electrode edge
     * is @p distance (negative inside the active region) and where the active
     * region's in-plane outward normal at the nearest edge point is
     * @p outward_normal.
     */
    dealii::Tensor<1, 3>
    surface_traction(double                      distance,
                     const dealii::Tensor<1, 3> &outward_normal,
                     bool                        top_face) const;

    /** How far the fringe band reaches into the active region from its edge. */
    double
    band_inward_extent() const;

    /** True if a point at signed distance @p distance lies in the fringe band. */
    bool
    in_fringe_band(double distance) const;

    /**
     * Change the fringing strength to @p new_kappa at fixed tau_n and s0
     * (tau_t follows), as parameter continuation in kappa does.
     */
    void
    set_fringing_strength(double new_kappa);

    /** One line for the log: tau_n, tau_t, kappa, s0, rho_g. */
    std::string
    summary() const;

    double          rho_g        = 0;
    double          tau_n        = 0;
    double          tau_t        = 0;
    double          kappa        = 0;
    double          fringe_width = 0;
    FringePlacement placement    = FringePlacement::centred;

    /** tau_t, kappa and s0 as given (empty: derive it). */
    ParameterTools::OptionalNumber tau_t_entry, kappa_entry, fringe_width_entry;

    /** Sheet thickness D0, the length unit. */
    static constexpr double thickness = 1.0;
  };
} // namespace buckle
