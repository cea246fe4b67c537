manifold_test(grid_test SOURCES occupancy_grid_test.cpp ray_insertion_test.cpp distance_field_test.cpp
              DEPS manifold::grid manifold::test_support)
