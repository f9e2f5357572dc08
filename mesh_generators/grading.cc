// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/mesh_generators/grading.h>

#include <algorithm>
#include <cmath>

namespace buckle
{
  Grading::Grading(const double start)
    : coordinates{start}
  {}

  void
  Grading::add_uniform(const double to, const unsigned int n)
  {
    const double from = coordinates.back();
    for (unsigned int k = 1; k <= n; ++k)
      coordinates.push_back(from + (to - from) * k / n);
  }

  void
  Grading::add_sized(const double to, const double h)
  {
    add_uniform(
      to, std::max(1u, static_cast<unsigned int>(std::ceil((to - coordinates.back()) / h - 1e-9))));
  }

  unsigned int
  Grading::add_band(const double       edge,
                    const double       band_end,
                    const double       band_width,
                    const unsigned int elements)
  {
    unsigned int added = 0;
    for (const double stop : {edge, band_end})
      if (stop > coordinates.back() + 1e-12 * std::max(1.0, std::abs(band_end)))
        {
          const unsigned int n = std::max(1u,
                                          static_cast<unsigned int>(std::round(
                                            elements * (stop - coordinates.back()) / band_width)));
          add_uniform(stop, n);
          added += n;
        }
    return added;
  }

  double
  Grading::last_size() const
  {
    return coordinates.size() > 1 ? coordinates.back() - coordinates[coordinates.size() - 2] :
                                    coordinates.back();
  }

  void
  Grading::grow_to(const double       end,
                   const double       h_first,
                   const double       ratio,
                   const double       h_max,
                   const std::string &subsection,
                   const std::string &entry,
                   const std::string &what)
  {
    const double        start = coordinates.back();
    double              h     = h_first;
    std::vector<double> sizes;
    double              x = start;
    while (x < end - 1e-9 * end)
      {
        h = std::min(h * ratio, h_max);
        sizes.push_back(h);
        x += h;
        ParameterTools::require(sizes.size() <= ParameterTools::max_elements_per_direction,
                                subsection,
                                entry,
                                what + " would number more than 1e+06; raise the growth ratio "
                                       "or the element sizes");
      }
    if (sizes.size() > 1 && x - end > 0.5 * sizes.back())
      {
        x -= sizes.back();
        sizes.pop_back();
      }
    const double scale = (end - start) / (x - start);
    double       acc   = start;
    for (const double s : sizes)
      {
        acc += s * scale;
        coordinates.push_back(acc);
      }
    coordinates.back() = end;
  }
} // namespace buckle
