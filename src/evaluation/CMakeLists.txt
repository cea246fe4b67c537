# evaluation: metrics against references and truth (relations, ATE, map quality, landmark RMS,
# cleared area and its truth from the simulator's victim-sensor poses), map sharpness (no
# reference needed) and the scoring of a mission's outputs against a simulator's truth. Used by
# app and tests only: a mission never sees the truth.
manifold_module(evaluation
  SOURCES trajectory_metrics.cpp map_quality.cpp map_sharpness.cpp scoring.cpp landmark_score.cpp
          cleared_score.cpp cleared_truth.cpp
  DEPS manifold::common manifold::geometry manifold::grid manifold::mapping manifold::io
       manifold::sim manifold::sim_config ${OpenCV_LIBS})
