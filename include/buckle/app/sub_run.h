// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/output/run_summary.h>
#include <buckle/run/configuration.h>

#include <string>
#include <utility>
#include <vector>

namespace buckle
{
  /** An entry ("Annulus/Domain", "Prestretch/Stretch") and the value a sub-run gives it. */
  using Setting = std::pair<std::string, std::string>;

  /** The run's entries as parsed (ShortPRM text), for sub_run(). */
  std::string
  parameter_text(const Configuration &config);

  /**
   * One complete run of the program (a Driver on a fresh ParameterHandler)
   * in @p folder of @p config's output directory, with its own log.txt and
   * summary: the entries of @p parameters with @p settings changed (an
   * entry of a study that makes sub-runs, e.g. its 'Enabled', among them).
   */
  RunSummary
  sub_run(const Configuration        &config,
          const std::string          &parameters,
          const std::string          &folder,
          const std::vector<Setting> &settings);

  /** Append @p more to @p to. */
  inline void
  append(std::vector<Setting> &to, const std::vector<Setting> &more)
  {
    to.insert(to.end(), more.begin(), more.end());
  }

  /** @p x with ten significant digits, as an entry's value. */
  std::string
  entry_value(double x);
} // namespace buckle
