// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/scene.h>
#include <buckle/fe/problem.h>
#include <buckle/fe/symmetry_images.h>

#include <memory>
#include <string>
#include <vector>

namespace buckle
{
  /**
   * The distinct solutions known on one mesh, with their mirror images under
   * the scene's symmetries: decides whether a converged state is new, the
   * same as a known solution, or equivalent to one (its image). Two states
   * are the same if |u - v| <= tolerance max(|u|, |v|) (Euclidean norms of the
   * displacement). An image equal to its own solution (a symmetric shape) is
   * not kept.
   */
  class SolutionSet
  {
  public:
    SolutionSet(const Problem &problem, const Scene &scene, double tolerance);

    /** Which known state @p x is, if any. */
    struct Match
    {
      bool         found = false;
      unsigned int id    = 0;
      std::string  image; // empty: the solution itself
    };

    Match
    find(const BlockVector &x) const;

    /** Keep @p x as solution @p id; returns its distinct images. */
    std::vector<BlockVector>
    add(const BlockVector &x, unsigned int id);

    /** The solutions themselves (no images), in the order added. */
    std::vector<BlockVector>
    solutions() const;

    /** The symmetries' names, for the log. */
    std::vector<std::string>
    symmetry_names() const;

    /** Rebuild the image maps after the problem's mesh was rebuilt (same mesh). */
    void
    mesh_rebuilt();

  private:
    struct Known
    {
      BlockVector  u;
      unsigned int id;
      std::string  image;
    };

    const Problem                  &problem;
    const Scene                    &scene;
    double                          tolerance;
    std::unique_ptr<SymmetryImages> images;
    std::vector<Known>              known;
  };
} // namespace buckle
