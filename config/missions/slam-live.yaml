# SLAM settings of live missions (the built-in mission defaults, config/mission_config.h
# DefaultMissionSlamConfig): the four settings where the recorded live missions and the public
# logs measured otherwise (issue 12's closing note has the tables). Every other key keeps
# config/slam.yaml's default, and what that leaves to the input (the motion prior, other robots
# left out of matching) is chosen as for any input: the robots' odometry, a team of several.
slam:
  degenerate_keeps_prediction: true  # along a featureless corridor the odometry stands, and so
                                     # does its uncertainty in the links made there; within
                                     # near_degenerate_decades (1) of degenerate, in part
  odometry_gate:
    translation_m: 0.15              # a match this far from the odometry's step is refused
    unsettled: true                  # and one that never settled (crept along a weak direction)
loop_closure:
  proximity_min_node_gap: 3          # every node is also matched with its own track's nodes 3 or
                                     # more nodes back: the chain is tied across more than one
                                     # link (less heading drift)
  online_every_nodes: 0              # no online closing passes: on recorded live sessions they did
                                     # not help (mission_config.h has the figures); when on, e.g. 25,
  online_proximity: false            # they close through landmarks only: proximity closures of a
                                     # graph still growing stay in it unaudited
