# SPDX-License-Identifier: LGPL-2.1-or-later
# The tests of source/axisymmetric/ (deal.II harness; see ../CMakeLists.txt).
deal_ii_pickup_tests()
