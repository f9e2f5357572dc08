// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/elasticity_system.h>
#include <buckle/load_parameter.h>
#include <buckle/parameters.h>
#include <buckle/scene.h>

namespace buckle
{
  LoadParameter::LoadParameter(const std::string &name, Scene &scene, const ElectrodeLoads &given)
    : parameter_name(name)
    , scene(scene)
    , given(given)
  {
    if (name != "kappa" && name != "rho_g" && name != "tau_n")
      throw InputError("unknown load parameter '" + name + "' (tau_n, kappa or rho_g)");
  }

  double
  LoadParameter::given_value() const
  {
    return parameter_name == "kappa" ? given.kappa :
           parameter_name == "tau_n" ? given.tau_n :
                                       given.rho_g;
  }

  void
  LoadParameter::set(const double value, ElasticitySystem &system) const
  {
    ElectrodeLoads loads = given;
    if (parameter_name == "kappa" && value != given.kappa)
      loads.set_fringing_strength(value);
    else if (parameter_name == "rho_g" && value != given.rho_g)
      loads.rho_g = value;
    else if (parameter_name == "tau_n" && value != given.tau_n)
      {
        // tau_t follows at fixed kappa and s0.
        loads.tau_n = value;
        loads.tau_t = loads.fringe_width > 0 ?
                        loads.kappa * ElectrodeLoads::thickness * value / loads.fringe_width :
                        0.0;
      }
    scene.set_electrode_loads(loads);
    system.update_external_force();
  }
} // namespace buckle
