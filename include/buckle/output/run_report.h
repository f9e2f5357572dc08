// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/output/run_summary.h>

#include <deal.II/base/conditional_ostream.h>

namespace buckle
{
  /**
   * The log's results block of a run: energy and its parts, deflections,
   * iterations, error norms, the solutions ranked by energy, the fit, the
   * voltage series, DoFs, memory and wall time.
   */
  void
  report_results(const RunSummary &summary, const dealii::ConditionalOStream &pcout);
} // namespace buckle
