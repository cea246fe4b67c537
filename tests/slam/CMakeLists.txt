if(NOT TARGET manifold_slam)
  return()
endif()
manifold_test(slam_evaluation_test SOURCES evaluation_test.cpp DEPS manifold::slam)
manifold_test(slam_robot_slam_test
  SOURCES robot_slam_test.cpp ${PROJECT_SOURCE_DIR}/tests/matching/synthetic_world.cpp
  DEPS manifold::slam)
target_include_directories(slam_robot_slam_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/matching)
manifold_test(slam_loop_closure_test
  SOURCES loop_closure_test.cpp ${PROJECT_SOURCE_DIR}/tests/matching/synthetic_world.cpp
  DEPS manifold::slam)
target_include_directories(slam_loop_closure_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/matching)
