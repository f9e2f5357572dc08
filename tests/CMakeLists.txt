set(TEST_TARGET buckle)
set(TEST_LIBRARIES buckle_lib)
deal_ii_pickup_tests()
