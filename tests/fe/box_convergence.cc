// SPDX-License-Identifier: LGPL-2.1-or-later
// Manufactured isochoric solution on the box (prm/verification/box-mms.prm):
// the errors of Q2-Q1 under uniform refinement must show the optimal orders,
// |u - u_h|_L2 ~ h^3, |u - u_h|_H1 ~ h^2, |p - p_h|_L2 ~ h^2.
#include "test_tools.h"

#include <fstream>
#include <sstream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ifstream                            in(BUCKLE_SOURCE_DIR "/prm/verification/box-mms.prm");
  std::ostringstream                       text;
  text << in.rdbuf();

  std::ostream      &out = buckle_test::output();
  buckle::ErrorNorms previous;
  for (const unsigned int n : {2, 4, 8})
    {
      const auto  s = buckle_test::run(text.str() +
                                      "\nset Output directory = out\n"
                                       "subsection Output\n set Write VTU = false\nend\n"
                                       "subsection Box\n  set Subdivisions = " +
                                      std::to_string(n) + ", " + std::to_string(n) + ", " +
                                      std::to_string(n) + "\nend\n");
      const auto &e = *s.errors;
      out << "h = 1/" << n << ": |u-u_h|_L2 " << buckle_test::round(e.u_L2, 2) << "  |u-u_h|_H1 "
          << buckle_test::round(e.u_H1, 2) << "  |p-p_h|_L2 " << buckle_test::round(e.p_L2, 2);
      if (n > 2)
        {
          const double r_u  = std::log2(previous.u_L2 / e.u_L2);
          const double r_h1 = std::log2(previous.u_H1 / e.u_H1);
          const double r_p  = std::log2(previous.p_L2 / e.p_L2);
          out << "  orders " << buckle_test::round(r_u, 2) << ' ' << buckle_test::round(r_h1, 2)
              << ' ' << buckle_test::round(r_p, 2)
              << "  optimal: " << ((r_u > 2.8 && r_h1 > 1.85 && r_p > 1.85) ? "yes" : "NO");
        }
      out << std::endl;
      previous = e;
    }
}
