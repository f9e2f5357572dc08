// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/fe/symmetry_images.h>

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/numerics/vector_tools_evaluate.h>

#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    // A point quantised to a grid much finer than any element, as a key.
    struct Key
    {
      std::array<long long, 3> q;
      unsigned int             component;
      bool
      operator==(const Key &o) const
      {
        return q == o.q && component == o.component;
      }
    };
    struct KeyHash
    {
      std::size_t
      operator()(const Key &k) const
      {
        std::size_t h = k.component;
        for (const long long v : k.q)
          h = h * 1000003u ^ std::hash<long long>()(v);
        return h;
      }
    };
    constexpr double resolution = 1e-7; // in D0; support points differ by >> this

    std::array<long long, 3>
    quantise(const Point<3> &p)
    {
      return {{std::llround(p[0] / resolution),
               std::llround(p[1] / resolution),
               std::llround(p[2] / resolution)}};
    }

    /** (point, component) -> DoF. */
    using DofTable = std::unordered_map<Key, types::global_dof_index, KeyHash>;

    /** The component of every owned DoF (the block numbering is component-wise). */
    std::map<types::global_dof_index, unsigned int>
    owned_components(const Problem &problem)
    {
      std::vector<types::global_dof_index>            indices(problem.fe.n_dofs_per_cell());
      std::map<types::global_dof_index, unsigned int> component;
      for (const auto &cell : problem.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(indices);
            for (unsigned int i = 0; i < indices.size(); ++i)
              if (problem.owned_dofs.is_element(indices[i]))
                component[indices[i]] = problem.fe.system_to_component_index(i).first;
          }
      return component;
    }

    /** Every rank's (support point, component) -> DoF, gathered from the owned ones. */
    DofTable
    all_ranks_dofs(const MPI_Comm                              comm,
                   const std::vector<Point<3>>                &points,
                   const std::vector<unsigned int>            &components,
                   const std::vector<types::global_dof_index> &dofs)
    {
      std::vector<std::array<double, 4>> mine(points.size());
      for (unsigned int i = 0; i < points.size(); ++i)
        mine[i] = {{points[i][0], points[i][1], points[i][2], double(components[i])}};
      const auto all_points = Utilities::MPI::all_gather(comm, mine);
      const auto all_dofs   = Utilities::MPI::all_gather(comm, dofs);
      DofTable   dof_at;
      for (unsigned int r = 0; r < all_points.size(); ++r)
        for (unsigned int i = 0; i < all_points[r].size(); ++i)
          {
            const auto &a = all_points[r][i];
            dof_at[Key{quantise(Point<3>(a[0], a[1], a[2])), static_cast<unsigned int>(a[3])}] =
              all_dofs[r][i];
          }
      return dof_at;
    }

    /** The DoF of component @p c at the point @p p (or a neighbour on the grid); false if none. */
    bool
    lookup(const DofTable          &dof_at,
           const Point<3>          &p,
           const unsigned int       c,
           types::global_dof_index &dof)
    {
      const auto q = quantise(p);
      for (int dx = -1; dx <= 1; ++dx) // neighbours, against rounding at cell edges
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz)
            {
              const auto it = dof_at.find(Key{{{q[0] + dx, q[1] + dy, q[2] + dz}}, c});
              if (it != dof_at.end())
                {
                  dof = it->second;
                  return true;
                }
            }
      return false;
    }

    /** The images of @p points under @p symmetry. */
    std::vector<Point<3>>
    mirror(const Symmetry &symmetry, const std::vector<Point<3>> &points)
    {
      std::vector<Point<3>> mirrored(points.size());
      for (unsigned int i = 0; i < points.size(); ++i)
        mirrored[i] = Point<3>(symmetry.reflection * points[i] + symmetry.shift);
      return mirrored;
    }
  } // namespace

  SymmetryImages::SymmetryImages(const Problem &problem, const std::vector<Symmetry> &symmetries)
    : problem(problem)
    , symmetries(symmetries)
  {
    std::map<types::global_dof_index, Point<3>> support_points;
    DoFTools::map_dofs_to_support_points(problem.mapping, problem.dof_handler, support_points);

    const std::map<types::global_dof_index, unsigned int> component = owned_components(problem);
    std::vector<Point<3>>                                 points;
    for (const auto &[dof, c] : component)
      {
        dofs.push_back(dof);
        components.push_back(c);
        points.push_back(support_points.at(dof));
      }
    if (symmetries.empty())
      return;

    // Every rank's (point, component) -> DoF, to find the DoF at a mirrored
    // point wherever it is owned.
    const DofTable dof_at = all_ranks_dofs(problem.comm, points, components, dofs);

    for (const auto &symmetry : symmetries)
      {
        // On a mesh that is itself symmetric the mirrored support points are
        // support points: the image is a signed permutation of the DoFs.
        Map  map;
        bool matched = true;
        for (unsigned int i = 0; i < points.size() && matched; ++i)
          {
            const Point<3>     mirrored(symmetry.reflection * points[i] + symmetry.shift);
            const unsigned int c = components[i];
            for (unsigned int d = 0; d < 4 && matched; ++d)
              {
                const double            weight = (c == 3) ? (d == 3 ? 1.0 : 0.0) :
                                                 (d == 3) ? 0.0 :
                                                            symmetry.reflection[c][d];
                types::global_dof_index j;
                if (weight == 0)
                  continue;
                if (lookup(dof_at, mirrored, d, j))
                  map.terms.push_back({i, j, weight});
                else
                  matched = false;
              }
          }
        matched = Utilities::MPI::min(matched ? 1 : 0, problem.comm) == 1;
        if (matched)
          {
            IndexSet needed = problem.owned_dofs;
            for (const auto &t : map.terms)
              needed.add_index(t.source);
            needed.compress();
            const types::global_dof_index n_u = problem.dofs_per_block[0];
            map.ghosts = {needed.get_view(0, n_u), needed.get_view(n_u, problem.n_dofs())};
            maps.push_back(std::move(map));
            caches.emplace_back();
            continue;
          }

        // Otherwise interpolate: evaluate the solution at the mirrored points
        // on whichever rank owns them.
        const std::vector<Point<3>> mirrored = mirror(symmetry, points);
        auto cache = std::make_unique<Utilities::MPI::RemotePointEvaluation<3>>(1e-8);
        cache->reinit(mirrored, problem.triangulation, problem.mapping);
        AssertThrow(cache->all_points_found(),
                    ExcMessage("the symmetry '" + symmetry.name +
                               "' maps mesh points outside the mesh"));
        maps.emplace_back();
        caches.push_back(std::move(cache));
      }
  }

  SymmetryImages::~SymmetryImages() = default;

  BlockVector
  SymmetryImages::image(const BlockVector &x, const unsigned int k) const
  {
    BlockVector image = problem.make_vector();
    if (!caches[k])
      {
        BlockVector source(problem.owned_partitioning, maps[k].ghosts, problem.comm);
        source = x;
        std::vector<double> values(dofs.size(), 0.0);
        for (const auto &t : maps[k].terms)
          values[t.target] += t.weight * source(t.source);
        for (unsigned int i = 0; i < dofs.size(); ++i)
          image(dofs[i]) = values[i];
      }
    else
      {
        const BlockVector ghosted = problem.make_ghosted(x);
        const auto values = VectorTools::point_values<4>(*caches[k], problem.dof_handler, ghosted);
        const Tensor<2, 3> &S = symmetries[k].reflection;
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
      }
    image.compress(VectorOperation::insert);
    problem.constraints.distribute(image);
    return image;
  }
} // namespace buckle
