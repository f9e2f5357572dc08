// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/electrode_loads.h>
#include <buckle/core/parameter_tools.h>

#include <deal.II/base/exceptions.h>

#include <cmath>
#include <sstream>

namespace buckle
{
  void
  ElectrodeLoads::add_parameters(dealii::ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Loads");
    section.add("Gravity",
                rho_g,
                "0",
                dealii::Patterns::Double(0.0),
                "rho g, the weight per unit reference volume (stress unit per D0); "
                "the body force is -rho_g e_z.");
    section.add("Normal traction",
                tau_n,
                "0",
                dealii::Patterns::Double(0.0),
                "tau_n, the electrostatic pressure on both electrode faces, pointing "
                "into the sheet.");
    section.add("Tangential traction",
                tau_t_entry,
                "",
                dealii::Patterns::Anything(),
                "tau_t, the fringing traction in the band at the electrode edge. "
                "Give exactly two of tau_t, kappa and the fringe width (or all "
                "three, consistent); empty means 'derive it'.");
    section.add("Fringing strength",
                kappa_entry,
                "",
                dealii::Patterns::Anything(),
                "kappa = (s0/D0)(tau_t/tau_n). Empty means 'derive it'.");
    section.add("Fringe width",
                fringe_width_entry,
                "",
                dealii::Patterns::Anything(),
                "s0, the width of the band carrying tau_t, in D0 units. Empty means "
                "'derive it'.");
    section.add(
      "Fringe placement",
      [this](const std::string &where) {
        placement = (where == "inside")  ? FringePlacement::inside :
                    (where == "outside") ? FringePlacement::outside :
                                           FringePlacement::centred;
      },
      "centred",
      dealii::Patterns::Selection("centred|inside|outside"),
      "Where the fringe band lies relative to the electrode edge.");
  }

  void
  ElectrodeLoads::check()
  {
    const std::string sec = "Loads";

    const bool has_tau_t = tau_t_entry.given();
    const bool has_kappa = kappa_entry.given();
    const bool has_width = fringe_width_entry.given();
    if (has_tau_t)
      tau_t = tau_t_entry.value();
    if (has_kappa)
      kappa = kappa_entry.value();
    if (has_width)
      fringe_width = fringe_width_entry.value();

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
