#graph : the manifold of Pfingsthorn, Slamet, Visser 2007(nodes with raw scans, links with
#covariances, components, landmark observations) and the plain pose - graph value.
manifold_module(graph SOURCES graph.cpp graph_data.cpp pose_graph.cpp DEPS
                    manifold::common manifold::geometry manifold::scan Eigen3::Eigen)
