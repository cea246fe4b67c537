manifold_module(matching SOURCES prepared_scan.cpp local_map.cpp weighted_scan_matcher.cpp correlative_matcher.cpp branch_bound_matcher.cpp
                DEPS manifold::scan manifold::geometry Eigen3::Eigen)
