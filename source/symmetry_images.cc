#include <buckle/parameters.h>
#include <buckle/symmetry_images.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/numerics/vector_tools_evaluate.h>

#include <map>

namespace buckle
{
  using namespace dealii;

  SymmetryImages::SymmetryImages(const Problem &problem, const std::vector<Symmetry> &symmetries)
    : problem(problem)
    , symmetries(symmetries)
  {
    std::map<types::global_dof_index, Point<3>> support_points;
    DoFTools::map_dofs_to_support_points(problem.mapping, problem.dof_handler, support_points);

    // The component of every DoF (block numbering is component-wise).
    std::vector<unsigned int>             component_of(problem.fe.n_dofs_per_cell());
    std::vector<types::global_dof_index>  indices(problem.fe.n_dofs_per_cell());
    std::map<types::global_dof_index, unsigned int> component;
    for (const auto &cell : problem.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(indices);
          for (unsigned int i = 0; i < indices.size(); ++i)
            if (problem.owned_dofs.is_element(indices[i]))
              component[indices[i]] = problem.fe.system_to_component_index(i).first;
        }

    std::vector<Point<3>> points;
    for (const auto &[dof, c] : component)
      {
        dofs.push_back(dof);
        components.push_back(c);
        points.push_back(support_points.at(dof));
      }

    for (const auto &symmetry : symmetries)
      {
        std::vector<Point<3>> mirrored(points.size());
        for (unsigned int i = 0; i < points.size(); ++i)
          mirrored[i] = Point<3>(symmetry.reflection * points[i] + symmetry.shift);
        auto cache = std::make_unique<Utilities::MPI::RemotePointEvaluation<3>>(1e-8);
        cache->reinit(mirrored, problem.triangulation, problem.mapping);
        AssertThrow(cache->all_points_found(),
                    ExcMessage("the symmetry '" + symmetry.name +
                               "' maps mesh points outside the mesh"));
        caches.push_back(std::move(cache));
      }
  }

  SymmetryImages::~SymmetryImages() = default;

  BlockVector
  SymmetryImages::image(const BlockVector &x, const unsigned int k) const
  {
    const BlockVector ghosted = problem.make_ghosted(x);
    const auto values = VectorTools::point_values<4>(*caches[k], problem.dof_handler, ghosted);
    const Tensor<2, 3> &S     = symmetries[k].reflection;
    BlockVector         image = problem.make_vector();
    for (unsigned int i = 0; i < dofs.size(); ++i)
      {
        const unsigned int c = components[i];
        double             v = 0;
        if (c == 3)
          v = values[i][3];
        else
          for (unsigned int d = 0; d < 3; ++d)
            v += S[c][d] * values[i][d];
        image(dofs[i]) = v;
      }
    image.compress(VectorOperation::insert);
    problem.constraints.distribute(image);
    return image;
  }
} // namespace buckle
