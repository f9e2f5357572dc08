#pragma once

#include <buckle/problem.h>
#include <buckle/scene.h>

#include <deal.II/base/mpi_remote_point_evaluation.h>

#include <memory>
#include <string>
#include <vector>

namespace buckle
{
  /**
   * Mirror images of discrete solutions under a scene's symmetries, on one
   * mesh: the image of (u, p) is interpolated at the support points of the
   * space, u'(X) = S u(S X + b), p'(X) = p(S X + b), by evaluating the
   * solution at the mirrored points (on whichever rank owns them). On a mesh
   * that is itself symmetric the image is exact; otherwise it is within the
   * interpolation error. Set up once per mesh (the point search), then cheap.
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
    const Problem &                                                          problem;
    std::vector<Symmetry>                                                    symmetries;
    std::vector<dealii::types::global_dof_index>                             dofs; // owned
    std::vector<unsigned int>                                                components;
    std::vector<std::unique_ptr<dealii::Utilities::MPI::RemotePointEvaluation<3>>> caches;
  };
} // namespace buckle
