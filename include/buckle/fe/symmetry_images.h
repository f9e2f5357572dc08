// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/scene.h>
#include <buckle/fe/problem.h>

#include <deal.II/base/mpi_remote_point_evaluation.h>

#include <memory>
#include <string>
#include <vector>

namespace buckle
{
  /**
   * Mirror images of discrete solutions under a scene's symmetries, on one
   * mesh: u'(X) = S u(S X + b), p'(X) = p(S X + b) at the support points of
   * the space. On a mesh that is itself symmetric (every mirrored support
   * point is a support point) the image is a signed permutation of the DoFs,
   * found once by matching points; otherwise the solution is evaluated at
   * the mirrored points (on whichever rank owns them), which is within the
   * interpolation error and much slower.
   */
  class SymmetryImages
  {
  public:
    SymmetryImages(const Problem &problem, const std::vector<Symmetry> &symmetries);
    ~SymmetryImages();

    unsigned int
    size() const
    {
      return symmetries.size();
    }

    const std::string &
    name(const unsigned int k) const
    {
      return symmetries[k].name;
    }

    /** The image of the owned vector @p x under symmetry @p k. */
    BlockVector
    image(const BlockVector &x, unsigned int k) const;

  private:
    const Problem                               &problem;
    std::vector<Symmetry>                        symmetries;
    std::vector<dealii::types::global_dof_index> dofs; // owned
    std::vector<unsigned int>                    components;
    /** A signed permutation: image[dofs[target]] += weight x[source]. */
    struct Map
    {
      struct Term
      {
        unsigned int                    target;
        dealii::types::global_dof_index source;
        double                          weight;
      };
      std::vector<Term>             terms;
      std::vector<dealii::IndexSet> ghosts; // owned + sources, per block
    };
    std::vector<Map> maps;
    std::vector<std::unique_ptr<dealii::Utilities::MPI::RemotePointEvaluation<3>>>
      caches; // null: map
  };
} // namespace buckle
