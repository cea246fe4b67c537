# SLAM settings for logs of sparse keyframes, such as the GMapping-corrected Intel and ACES logs
# in ../shared/datasets (one scan every metre or 0.5 rad, about 3 s apart): use with
#   manifold replay intel-corrected.log.gz --motion-prior odometry --config config/slam-keyframes.yaml
# Every other key keeps config/slam.yaml's default. Measured with scripts/bench.sh (closing
# note of the SLAM core issue).
slam:
  matcher:
    min_overlap_ratio: 0.15         # consecutive keyframes around corners overlap 19-24%
loop_closure:
  online_every_nodes: 25            # close loops while the drift is small...
  proximity_stride: 1               # ...from every node...
  proximity_radius_m: 2.0           # ...over a wider neighbourhood, with a wider search (the
  proximity_window_m: 1.0           # drift met when a loop closes in ACES is 0.6-1 m)
  proximity_window_rad: 0.15
  proximity_max_match_from_guess_m: 1.0
  min_overlap_ratio: 0.45           # keyframes a metre apart overlap less than dense scans
  loss_scale: 10                    # Cauchy loss in the refits: a few bad links no longer bend
                                    # the graph (Intel aligned ATE 0.222 -> 0.107 m; ACES and the
                                    # MIT CSAIL defaults unchanged)
