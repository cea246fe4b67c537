manifold_test(graph_test SOURCES graph_test.cpp pose_graph_test.cpp DEPS manifold::graph Threads::Threads)
