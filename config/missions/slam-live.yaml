# SLAM settings of live missions (the built-in mission defaults, io/mission_config.h
# DefaultMissionSlamConfig): live robots have odometry and see each other. Every other key
# keeps config/slam.yaml's default.
slam:
  motion_prior: odometry             # the robots' odometry seeds each match
  degenerate_keeps_prediction: true  # along a featureless corridor the odometry stands
  odometry_gate:
    translation_m: 0.15              # a match this far from the odometry's step is refused
    unsettled: true                  # and one that never settled (crept along a weak direction)
  correlative_fallback:
    enabled: false                   # wide searches alias along corridors
  relocalization:
    old_window_m: 0.3                # odometry drifts little: search old nodes narrowly
    old_window_rad: 0.1
  matcher:
    drop_blobs_narrower_than_m: 0.8  # other robots (0.6 m discs) are left out of matching
loop_closure:
  proximity_stride: 1                # before the outputs, every node is also matched with its own
  proximity_min_node_gap: 3          # track's nearest node 3 or more nodes back within 2 m: the
  proximity_radius_m: 2.0            # chain is tied across more than one link (less heading drift)
  online_proximity: false            # online passes close through landmarks only: proximity closures
                                     # of a graph still growing stay in it unaudited (mission_config.h)
