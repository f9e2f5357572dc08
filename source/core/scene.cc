// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/electrode_loads.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/core/registry.h>
#include <buckle/core/scene.h>

#include <deal.II/base/symmetric_tensor.h>

#include <map>

namespace buckle
{
  std::vector<Symmetry>
  Scene::all_products(const std::vector<Symmetry> &generators)
  {
    std::vector<Symmetry> all;
    for (unsigned int subset = 1; subset < (1u << generators.size()); ++subset)
      {
        Symmetry product{"", dealii::unit_symmetric_tensor<3>(), dealii::Tensor<1, 3>()};
        for (unsigned int g = 0; g < generators.size(); ++g)
          if (subset & (1u << g))
            {
              // X -> S_g (S X + b) + b_g
              product.name += (product.name.empty() ? "" : " + ") + generators[g].name;
              product.shift      = generators[g].reflection * product.shift + generators[g].shift;
              product.reflection = generators[g].reflection * product.reflection;
            }
        all.push_back(product);
      }
    return all;
  }

  Symmetry
  Scene::axis_mirror(const std::string           &name,
                     const std::array<double, 3> &diagonal,
                     const dealii::Tensor<1, 3>  &shift)
  {
    Symmetry s{name, dealii::Tensor<2, 3>(), shift};
    for (unsigned int d = 0; d < 3; ++d)
      s.reflection[d][d] = diagonal[d];
    return s;
  }

  namespace
  {
    using Scenes = Registry<Scene::Registration::Create>;

    std::map<std::string, Scenes::Entry> &
    registry()
    {
      return Scenes::entries();
    }
  } // namespace

  Scene::Registration::Registration(const std::string &name,
                                    const std::string &documentation,
                                    const Create      &create)
  {
    registry()[name] = {documentation, create};
  }

  std::string
  Scene::names()
  {
    return Scenes::names();
  }

  std::string
  Scene::documentation()
  {
    std::string text = "Which geometry to simulate:";
    for (const auto &[name, entry] : registry())
      text += " '" + name + "' (" + entry.documentation + ");";
    text.back() = '.';
    return text;
  }

  void
  Scene::set_electrode_loads(const ElectrodeLoads &)
  {
    throw InputError("the scene has no electrode loads to change");
  }

  std::map<std::string, std::unique_ptr<Scene>>
  Scene::create_all(const ElectrodeLoads &loads, dealii::ParameterHandler &prm)
  {
    std::map<std::string, std::unique_ptr<Scene>> scenes;
    for (const auto &[name, entry] : registry())
      {
        scenes[name] = entry.create(loads);
        scenes[name]->add_parameters(prm);
      }
    return scenes;
  }
} // namespace buckle
