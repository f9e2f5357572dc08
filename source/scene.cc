#include <buckle/electrode_loads.h>
#include <buckle/mesh_generators/annulus.h>
#include <buckle/mesh_generators/box.h>
#include <buckle/mesh_generators/disc.h>
#include <buckle/mesh_generators/strip.h>
#include <buckle/parameters.h>
#include <buckle/scene.h>

namespace buckle
{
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
