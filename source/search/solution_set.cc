// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/search/solution_set.h>

#include <algorithm>

namespace buckle
{
  namespace
  {
    bool
    same_displacement(const BlockVector &u, const BlockVector &v, const double tolerance)
    {
      BlockVector d = u;
      d -= v;
      const double scale = std::max(u.block(0).l2_norm(), v.block(0).l2_norm());
      return d.block(0).l2_norm() <= tolerance * scale;
    }
  } // namespace

  SolutionSet::SolutionSet(const Problem &problem, const Scene &scene, const double tolerance)
    : problem(problem)
    , scene(scene)
    , tolerance(tolerance)
    , images(std::make_unique<SymmetryImages>(problem, scene.symmetries()))
  {}

  void
  SolutionSet::mesh_rebuilt()
  {
    images = std::make_unique<SymmetryImages>(problem, scene.symmetries());
  }

  SolutionSet::Match
  SolutionSet::find(const BlockVector &x) const
  {
    for (const auto &k : known)
      if (same_displacement(x, k.u, tolerance))
        return {true, k.id, k.image};
    return {};
  }

  std::vector<BlockVector>
  SolutionSet::add(const BlockVector &x, const unsigned int id)
  {
    known.push_back({x, id, ""});
    std::vector<BlockVector> new_images;
    for (unsigned int k = 0; k < images->size(); ++k)
      {
        BlockVector y = images->image(x, k);
        if (same_displacement(x, y, tolerance))
          continue;
        known.push_back({y, id, images->name(k)});
        new_images.push_back(y);
      }
    return new_images;
  }

  std::vector<BlockVector>
  SolutionSet::solutions() const
  {
    std::vector<BlockVector> s;
    for (const auto &k : known)
      if (k.image.empty())
        s.push_back(k.u);
    return s;
  }

  std::vector<std::string>
  SolutionSet::symmetry_names() const
  {
    std::vector<std::string> names;
    for (unsigned int k = 0; k < images->size(); ++k)
      names.push_back(images->name(k));
    return names;
  }
} // namespace buckle
