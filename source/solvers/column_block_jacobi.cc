// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/solvers/column_block_jacobi.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    /** More z planes than this: the mesh is not in layers. */
    constexpr unsigned int max_planes = 129;

    /** Orders points by coordinates, those closer than tol in each equal. */
    struct PointLess
    {
      double tol;
      bool
      operator()(const Point<3> &a, const Point<3> &b) const
      {
        for (unsigned int d = 0; d < 3; ++d)
          if (std::abs(a[d] - b[d]) > tol)
            return a[d] < b[d];
        return false;
      }
    };

    /** The support points of one cell's DoFs in MatrixFree (lexicographic) order. */
    class CellSupportPoints
    {
    public:
      CellSupportPoints(const MatrixFree<3, double> &data, const Mapping<3> &mapping)
        : data(data)
        , fe(data.get_dof_handler(0).get_fe())
        , lexicographic(data.get_shape_info(0).lexicographic_numbering)
        , fe_values(mapping,
                    fe,
                    Quadrature<3>(fe.get_unit_support_points()),
                    update_quadrature_points)
        , dof_indices(fe.n_dofs_per_cell())
        , points(fe.n_dofs_per_cell())
        , components(fe.n_dofs_per_cell())
        , global(fe.n_dofs_per_cell())
      {}

      /** Points, components and global DoF indices of @p lane of cell batch @p batch. */
      void
      reinit(const unsigned int batch, const unsigned int lane)
      {
        const auto cell = data.get_cell_iterator(batch, lane, 0);
        if (data.get_mg_level() != numbers::invalid_unsigned_int)
          cell->get_mg_dof_indices(dof_indices);
        else
          cell->get_dof_indices(dof_indices);
        fe_values.reinit(typename Triangulation<3>::cell_iterator(&cell->get_triangulation(),
                                                                  cell->level(),
                                                                  cell->index()));
        for (unsigned int k = 0; k < points.size(); ++k)
          {
            points[k]     = fe_values.quadrature_point(lexicographic[k]);
            components[k] = fe.system_to_component_index(lexicographic[k]).first;
            global[k]     = dof_indices[lexicographic[k]];
          }
      }

      const MatrixFree<3, double>         &data;
      const FiniteElement<3>              &fe;
      const std::vector<unsigned int>     &lexicographic;
      FEValues<3>                          fe_values;
      std::vector<types::global_dof_index> dof_indices;
      std::vector<Point<3>>                points;
      std::vector<unsigned int>            components;
      std::vector<types::global_dof_index> global;
    };

    /** Sorted distinct values of @p values on all ranks, closer than @p tol merged. */
    std::vector<double>
    distinct_values(std::vector<double> values, const double tol, const MPI_Comm comm)
    {
      const auto merge = [tol](std::vector<double> &v) {
        std::sort(v.begin(), v.end());
        v.erase(std::unique(v.begin(), v.end(), [tol](double a, double b) { return b - a <= tol; }),
                v.end());
      };
      merge(values);
      std::vector<double> all;
      for (const auto &part : Utilities::MPI::all_gather(comm, values))
        all.insert(all.end(), part.begin(), part.end());
      merge(all);
      return all;
    }

    /**
     * Where a DoF sits in its column: the column's key (the support point
     * with z = 0 on a mesh in layers, else the point itself) and its slot
     * (component and plane), from the z planes of all support points.
     */
    class ColumnLayout
    {
    public:
      ColumnLayout(const MatrixFree<3, double> &data, CellSupportPoints &cell_points)
      {
        const MPI_Comm      comm   = data.get_dof_handler(0).get_communicator();
        double              extent = 0;
        std::vector<double> z;
        for (unsigned int batch = 0; batch < data.n_cell_batches(); ++batch)
          for (unsigned int lane = 0; lane < data.n_active_entries_per_cell_batch(batch); ++lane)
            {
              cell_points.reinit(batch, lane);
              for (const Point<3> &p : cell_points.points)
                {
                  extent = std::max(extent, p.norm());
                  z.push_back(p[2]);
                }
            }
        less.tol = 1e-9 * Utilities::MPI::max(extent, comm);
        planes   = distinct_values(z, less.tol, comm);
        layered  = planes.size() <= max_planes;
      }

      Point<3>
      key(const Point<3> &p) const
      {
        return layered ? Point<3>(p[0], p[1], 0) : p;
      }

      unsigned int
      slot(const Point<3> &p, const unsigned int component) const
      {
        if (!layered)
          return component;
        const auto plane = std::lower_bound(planes.begin(), planes.end(), p[2] - less.tol);
        return component * planes.size() + static_cast<unsigned int>(plane - planes.begin());
      }

      unsigned int
      n_slots() const
      {
        return layered ? 3 * planes.size() : 3;
      }

      PointLess           less{0};
      std::vector<double> planes;
      bool                layered = false;
    };

    /** The operator's entries between DoFs of one column, and each owned DoF's place. */
    struct ColumnEntries
    {
      /** values[s](i) = A(i, j) for the DoF j of slot s in i's column. */
      std::vector<LinearAlgebra::distributed::Vector<double>> values;
      std::vector<Point<3>>                                   owned_key;
      std::vector<unsigned int>                               owned_slot;
    };

    /** A cell batch's DoFs: local index, column within the cell, slot; per lane. */
    struct BatchColumns
    {
      explicit BatchColumns(const unsigned int n_cell_dofs)
        : local(VectorizedArray<double>::size(), std::vector<unsigned int>(n_cell_dofs))
        , column(local)
        , slot(local)
      {}

      std::vector<std::vector<unsigned int>> local, column, slot;
    };

    ColumnEntries
    compute_entries(const MatrixFree<3, double>            &data,
                    CellSupportPoints                      &cell_points,
                    const ColumnLayout                     &layout,
                    const ColumnBlockJacobi::CellOperation &cell_operation)
    {
      ColumnEntries entries;
      entries.values.resize(layout.n_slots());
      for (auto &e : entries.values)
        data.initialize_dof_vector(e, 0);
      const auto        &partitioner = *entries.values[0].get_partitioner();
      const unsigned int n_owned     = partitioner.locally_owned_size();
      entries.owned_key.resize(n_owned);
      entries.owned_slot.assign(n_owned, 0);
      const unsigned int            n_cell_dofs = cell_points.points.size();
      BatchColumns                  batch_columns(n_cell_dofs);
      ColumnBlockJacobi::Integrator phi(data, 0, 0);
      for (unsigned int batch = 0; batch < data.n_cell_batches(); ++batch)
        {
          phi.reinit(batch);
          const unsigned int n_lanes = data.n_active_entries_per_cell_batch(batch);
          for (unsigned int lane = 0; lane < n_lanes; ++lane)
            {
              cell_points.reinit(batch, lane);
              std::map<Point<3>, unsigned int, PointLess> cell_columns(layout.less);
              for (unsigned int k = 0; k < n_cell_dofs; ++k)
                {
                  const Point<3>     p         = layout.key(cell_points.points[k]);
                  const unsigned int i         = partitioner.global_to_local(cell_points.global[k]);
                  batch_columns.local[lane][k] = i;
                  batch_columns.column[lane][k] =
                    cell_columns.emplace(p, cell_columns.size()).first->second;
                  batch_columns.slot[lane][k] =
                    layout.slot(cell_points.points[k], cell_points.components[k]);
                  if (i < n_owned)
                    {
                      entries.owned_key[i]  = p;
                      entries.owned_slot[i] = batch_columns.slot[lane][k];
                    }
                }
            }
          for (unsigned int j = 0; j < n_cell_dofs; ++j)
            {
              for (unsigned int i = 0; i < n_cell_dofs; ++i)
                phi.begin_dof_values()[i] = (i == j) ? 1. : 0.;
              cell_operation(phi);
              for (unsigned int lane = 0; lane < n_lanes; ++lane)
                for (unsigned int i = 0; i < n_cell_dofs; ++i)
                  if (batch_columns.column[lane][i] == batch_columns.column[lane][j])
                    entries.values[batch_columns.slot[lane][j]].local_element(
                      batch_columns.local[lane][i]) += phi.begin_dof_values()[i][lane];
            }
        }
      for (auto &e : entries.values)
        e.compress(VectorOperation::add);
      return entries;
    }
  } // namespace

  void
  ColumnBlockJacobi::initialize(const MatrixFree<3, double> &data,
                                const Mapping<3>            &mapping,
                                const IndexSet              &constrained,
                                const CellOperation         &cell_operation)
  {
    CellSupportPoints   cell_points(data, mapping);
    const ColumnLayout  layout(data, cell_points);
    const ColumnEntries entries     = compute_entries(data, cell_points, layout, cell_operation);
    const auto         &partitioner = *entries.values[0].get_partitioner();

    // the owned DoFs by column, and each column's inverse
    std::map<Point<3>, unsigned int, PointLess> columns(layout.less);
    std::vector<std::vector<unsigned int>>      members;
    for (unsigned int i = 0; i < entries.owned_key.size(); ++i)
      {
        const auto found = columns.emplace(entries.owned_key[i], members.size());
        if (found.second)
          members.emplace_back();
        members[found.first->second].push_back(i);
      }
    std::size_t n_entries = 0;
    for (const auto &dofs : members)
      n_entries += dofs.size() * dofs.size();
    block_dofs.clear();
    block_dofs.reserve(entries.owned_key.size());
    block_start.assign(1, 0);
    inverse_start.assign(1, 0);
    inverses.clear();
    inverses.reserve(n_entries);
    for (const auto &dofs : members)
      {
        const unsigned int n = dofs.size();
        FullMatrix<double> block(n, n);
        for (unsigned int a = 0; a < n; ++a)
          for (unsigned int b = 0; b < n; ++b)
            {
              const bool fixed = constrained.is_element(partitioner.local_to_global(dofs[a])) ||
                                 constrained.is_element(partitioner.local_to_global(dofs[b]));
              block(a, b) = fixed ?
                              double(a == b) :
                              entries.values[entries.owned_slot[dofs[b]]].local_element(dofs[a]);
            }
        block.gauss_jordan();
        for (unsigned int a = 0; a < n; ++a)
          for (unsigned int b = 0; b < n; ++b)
            inverses.push_back(std::isfinite(block(a, b)) ? block(a, b) : double(a == b));
        block_dofs.insert(block_dofs.end(), dofs.begin(), dofs.end());
        block_start.push_back(block_dofs.size());
        inverse_start.push_back(inverses.size());
      }
  }

  void
  ColumnBlockJacobi::vmult(VectorType &dst, const VectorType &src) const
  {
    for (unsigned int c = 0; c + 1 < block_start.size(); ++c)
      {
        const unsigned int first = block_start[c], n = block_start[c + 1] - first;
        const double      *inverse = inverses.data() + inverse_start[c];
        for (unsigned int a = 0; a < n; ++a)
          {
            double sum = 0;
            for (unsigned int b = 0; b < n; ++b)
              sum += inverse[a * n + b] * src.local_element(block_dofs[first + b]);
            dst.local_element(block_dofs[first + a]) = sum;
          }
      }
  }

  unsigned int
  ColumnBlockJacobi::max_block_size() const
  {
    unsigned int largest = 0;
    for (unsigned int c = 0; c + 1 < block_start.size(); ++c)
      largest = std::max(largest, block_start[c + 1] - block_start[c]);
    return largest;
  }

  std::size_t
  ColumnBlockJacobi::memory_consumption() const
  {
    return inverses.size() * sizeof(double) + block_dofs.size() * sizeof(unsigned int);
  }
} // namespace buckle
