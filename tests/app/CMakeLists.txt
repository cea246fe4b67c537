# The command line, run as a user would: the manifold executable on real files.
manifold_test(app_eval_cli_test SOURCES eval_cli_test.cpp DEPS manifold::io manifold::test_support)
add_dependencies(app_eval_cli_test manifold)
manifold_test(app_mission_cli_test SOURCES mission_cli_test.cpp
              DEPS manifold::io manifold::test_support web_test_support)
add_dependencies(app_mission_cli_test manifold)
manifold_test(app_hostile_files_test SOURCES hostile_files_test.cpp DEPS manifold::test_support)
add_dependencies(app_hostile_files_test manifold)
