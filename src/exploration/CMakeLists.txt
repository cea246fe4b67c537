manifold_module(exploration
                SOURCES cost_grid.cpp planner.cpp frontier.cpp assignment.cpp controller.cpp path_follower.cpp
                        explorer.cpp
                DEPS manifold::grid manifold::scan manifold::geometry manifold::common)
