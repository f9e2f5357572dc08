// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/electrode_loads.h>
#include <buckle/parameters.h>

#include <deal.II/base/exceptions.h>

#include <cmath>
#include <sstream>

namespace buckle
{
  void
  ElectrodeLoads::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Loads");
    prm.declare_entry("Gravity",
                      "0",
                      dealii::Patterns::Double(0.0),
                      "rho g, the weight per unit reference volume (stress unit per D0); "
                      "the body force is -rho_g e_z.");
    prm.declare_entry("Normal traction",
                      "0",
                      dealii::Patterns::Double(0.0),
                      "tau_n, the electrostatic pressure on both electrode faces, pointing "
                      "into the sheet.");
    prm.declare_entry("Tangential traction",
                      "",
                      dealii::Patterns::Anything(),
                      "tau_t, the fringing traction in the band at the electrode edge. "
                      "Give exactly two of tau_t, kappa and the fringe width (or all "
                      "three, consistent); empty means 'derive it'.");
    prm.declare_entry("Fringing strength",
                      "",
                      dealii::Patterns::Anything(),
                      "kappa = (s0/D0)(tau_t/tau_n). Empty means 'derive it'.");
    prm.declare_entry("Fringe width",
                      "",
                      dealii::Patterns::Anything(),
                      "s0, the width of the band carrying tau_t, in D0 units. Empty means "
                      "'derive it'.");
    prm.declare_entry("Fringe placement",
                      "centred",
                      dealii::Patterns::Selection("centred|inside|outside"),
                      "Where the fringe band lies relative to the electrode edge.");
    prm.leave_subsection();
  }

  void
  ElectrodeLoads::parse_parameters(dealii::ParameterHandler &prm)
  {
    const std::string sec = "Loads";
    prm.enter_subsection(sec);
    rho_g = prm.get_double("Gravity");
    tau_n = prm.get_double("Normal traction");

    const bool has_tau_t = ParameterTools::is_given(prm, "Tangential traction");
    const bool has_kappa = ParameterTools::is_given(prm, "Fringing strength");
    const bool has_width = ParameterTools::is_given(prm, "Fringe width");
    if (has_tau_t)
      tau_t = ParameterTools::get_finite_double(prm, "Tangential traction", sec);
    if (has_kappa)
      kappa = ParameterTools::get_finite_double(prm, "Fringing strength", sec);
    if (has_width)
      fringe_width = ParameterTools::get_finite_double(prm, "Fringe width", sec);

    const std::string where = prm.get("Fringe placement");
    placement               = (where == "inside")  ? FringePlacement::inside :
                              (where == "outside") ? FringePlacement::outside :
                                                     FringePlacement::centred;
    prm.leave_subsection();

    ParameterTools::require(!has_tau_t || tau_t >= 0,
                            sec,
                            "Tangential traction",
                            "must not be negative");
    ParameterTools::require(!has_kappa || kappa >= 0,
                            sec,
                            "Fringing strength",
                            "must not be negative");
    ParameterTools::require(!has_width || fringe_width > 0,
                            sec,
                            "Fringe width",
                            "must be positive");
    const int n_given = int(has_tau_t) + int(has_kappa) + int(has_width);
    if (n_given == 0 && tau_n == 0)
      return; // no electric field, no fringing
    ParameterTools::require(n_given >= 2,
                            sec,
                            "Tangential traction",
                            "give two of 'Tangential traction', 'Fringing strength' and "
                            "'Fringe width'");

    const double D0 = thickness;
    if (tau_n == 0)
      {
        // No field (the 0 kV case): no fringing traction whatever kappa says;
        // a given width still shapes the mesh, so that voltages share it.
        ParameterTools::require(tau_t == 0,
                                sec,
                                "Tangential traction",
                                "must be 0 when the normal traction is 0");
        tau_t = 0;
        if (!has_width)
          fringe_width = 0;
        return;
      }
    if (!has_tau_t)
      tau_t = kappa * D0 * tau_n / fringe_width;
    else if (!has_width)
      {
        ParameterTools::require(tau_t > 0,
                                sec,
                                "Fringe width",
                                "cannot be derived from kappa when tau_t = 0; give it");
        fringe_width = kappa * D0 * tau_n / tau_t;
        ParameterTools::require(fringe_width > 0,
                                sec,
                                "Fringe width",
                                "derived as kappa D0 tau_n / tau_t, must be positive");
      }
    else if (!has_kappa)
      kappa = (tau_n > 0) ? fringe_width * tau_t / (D0 * tau_n) : 0.0;
    else
      {
        const double implied = (tau_n > 0) ? fringe_width * tau_t / (D0 * tau_n) : 0.0;
        ParameterTools::require(std::abs(implied - kappa) <= 1e-6 * std::max(1.0, kappa),
                                sec,
                                "Fringing strength",
                                "is inconsistent with tau_t, tau_n and the fringe width "
                                "(they imply kappa = " +
                                  std::to_string(implied) + ")");
      }
    ParameterTools::require(tau_n > 0 || tau_t == 0,
                            sec,
                            "Tangential traction",
                            "must be 0 when the normal traction is 0");
  }

  dealii::Tensor<1, 3>
  ElectrodeLoads::body_force() const
  {
    dealii::Tensor<1, 3> b;
    b[2] = -rho_g;
    return b;
  }

  double
  ElectrodeLoads::band_inward_extent() const
  {
    switch (placement)
      {
        case FringePlacement::inside:
          return fringe_width;
        case FringePlacement::outside:
          return 0;
        default:
          return 0.5 * fringe_width;
      }
  }

  bool
  ElectrodeLoads::in_fringe_band(const double d) const
  {
    const double inward = band_inward_extent();
    return d >= -inward && d <= fringe_width - inward;
  }

  dealii::Tensor<1, 3>
  ElectrodeLoads::surface_traction(const double                d,
                                   const dealii::Tensor<1, 3> &outward_normal,
                                   const bool                  top_face) const
  {
    dealii::Tensor<1, 3> t;
    if (d < 0)
      t[2] = top_face ? -tau_n : tau_n;
    if (tau_t != 0 && in_fringe_band(d))
      t += tau_t * outward_normal;
    return t;
  }

  void
  ElectrodeLoads::set_fringing_strength(const double new_kappa)
  {
    AssertThrow(tau_n > 0 && fringe_width > 0,
                dealii::ExcMessage("kappa can only change with tau_n > 0 and s0 > 0"));
    kappa = new_kappa;
    tau_t = kappa * thickness * tau_n / fringe_width;
  }

  std::string
  ElectrodeLoads::summary() const
  {
    std::ostringstream s;
    s << "tau_n = " << tau_n << ", tau_t = " << tau_t << ", kappa = " << kappa
      << ", s0 = " << fringe_width << ", rho_g = " << rho_g;
    return s.str();
  }
} // namespace buckle
