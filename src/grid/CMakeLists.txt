manifold_module(grid SOURCES occupancy_grid.cpp ray_insertion.cpp distance_field.cpp
                DEPS manifold::common manifold::scan manifold::geometry)
