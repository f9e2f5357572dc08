#include <buckle/electrode_loads.h>
#include <buckle/mesh_generators/annulus.h>
#include <buckle/mesh_generators/box.h>
#include <buckle/mesh_generators/disc.h>
#include <buckle/mesh_generators/strip.h>
#include <buckle/parameters.h>
#include <buckle/scene.h>

#include <deal.II/base/symmetric_tensor.h>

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
  Scene::axis_mirror(const std::string &              name,
                     const std::array<double, 3> &     diagonal,
                     const dealii::Tensor<1, 3> &      shift)
  {
    Symmetry s{name, dealii::Tensor<2, 3>(), shift};
    for (unsigned int d = 0; d < 3; ++d)
      s.reflection[d][d] = diagonal[d];
    return s;
  }

  void
  Scene::declare_parameters(dealii::ParameterHandler &prm)
  {
    DiscScene::declare_parameters(prm);
    AnnulusScene::declare_parameters(prm);
    StripScene::declare_parameters(prm);
    BoxScene::declare_parameters(prm);
  }

  std::unique_ptr<Scene>
  Scene::create(const std::string &       name,
                dealii::ParameterHandler &prm,
                const ElectrodeLoads &    loads)
  {
    if (name == "disc")
      return std::make_unique<DiscScene>(prm, loads);
    if (name == "annulus")
      return std::make_unique<AnnulusScene>(prm, loads);
    if (name == "strip")
      return std::make_unique<StripScene>(prm, loads);
    if (name == "box")
      return std::make_unique<BoxScene>(prm);
    throw InputError("Scene: unknown scene '" + name + "'");
  }
} // namespace buckle
