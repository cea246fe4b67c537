# The USARSim client connection over real loopback TCP on ephemeral ports: against a fake
# plain-socket server in the test, and against the in-process `manifold sim` server.
manifold_test(usarsim_client_test SOURCES connection_test.cpp fake_server.cpp
              DEPS manifold::usarsim_client)
manifold_test(usarsim_client_sim_test SOURCES sim_server_test.cpp fake_server.cpp
              DEPS manifold::usarsim_client manifold::sim_server manifold::sim_config)
