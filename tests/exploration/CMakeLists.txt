manifold_test(exploration_test
              SOURCES frontier_test.cpp planner_test.cpp assignment_test.cpp controller_test.cpp
                      explorer_test.cpp
              DEPS manifold::exploration manifold::grid manifold::test_support)
manifold_benchmark(exploration_benchmark SOURCES exploration_benchmark.cpp
                   DEPS manifold::exploration manifold::grid manifold::test_support)
