// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/electrode_loads.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/core/registry.h>
#include <buckle/core/scene.h>

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/grid/grid_tools.h>

#include <cmath>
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

  bool
  Scene::ripple_path(const unsigned int             samples,
                     std::vector<dealii::Point<3>> &points,
                     double                        &length) const
  {
    if (!mounted_ripple_path(samples, points, length))
      return false;
    for (auto &p : points)
      p = stretch.reference(p);
    return true;
  }

  std::vector<Symmetry>
  Scene::symmetries() const
  {
    // Y -> S Y + b on the mounted sheet is X -> P^-1 (S P X + b) on the
    // reference, P = diag(lambda_x, lambda_y, 1): S X + P^-1 b, since every
    // mirror of a scene commutes with its prestretch (an axis mirror, or an
    // in-plane one under an equibiaxial stretch).
    std::vector<Symmetry> reference = mounted_symmetries();
    for (auto &s : reference)
      {
        const dealii::Point<3> b(s.shift);
        s.shift = stretch.reference(b);
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            {
              const double lambda_i = (i < 2 ? stretch.stretch(i) : 1.0);
              const double lambda_j = (j < 2 ? stretch.stretch(j) : 1.0);
              AssertThrow(std::abs(s.reflection[i][j] * (lambda_j - lambda_i)) < 1e-12,
                          dealii::ExcMessage("internal error: the mirror '" + s.name +
                                             "' does not commute with the prestretch"));
            }
      }
    return reference;
  }

  void
  Scene::create_reference_mesh(dealii::Triangulation<3> &tria) const
  {
    create_coarse_mesh(tria);
    if (!stretch.is_identity())
      dealii::GridTools::transform(
        [this](const dealii::Point<3> &Y) { return stretch.reference(Y); }, tria);
  }

  void
  Scene::set_prestretch(const Prestretch::Parameters &parameters)
  {
    stretch = Prestretch(parameters.lambda_x(), parameters.lambda_y(), prestretch_fixed_point());
  }

  dealii::Point<3>
  Scene::prestretch_fixed_point() const
  {
    return dealii::Point<3>(0, 0, 0.5 * ElectrodeLoads::thickness);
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
