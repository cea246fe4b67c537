# manifold SLAM configuration: the per-robot pipeline (Pfingsthorn, Slamet, Visser 2007) and
# the map renderer. These are the built-in defaults; `manifold replay --config FILE` and the
# mission files read the same keys. Units are in the key names.
slam:
  # none: the last estimate seeds each match (the paper's way; motion along a featureless
  # corridor is then unobservable); constant_velocity: the last displacement repeated (still
  # laser only); odometry: the odometry increment (a step without a reading falls back to
  # constant velocity); auto: odometry where the input has real odometry (live robots and their
  # session logs; a replayed CARMEN log is measured first), else constant_velocity.
  motion_prior: auto
  new_node:                 # a node + link is made when the match against the current node...
    distance_m: 0.5         # ...has moved this far,
    rotation_rad: 0.35      # ...or turned this much,
    max_sigma_m: 0.05       # ...or grew this uncertain (1 sigma, largest direction),
    max_sigma_rad: 0.02
    min_overlap_ratio: 0.6  # ...or overlaps less.
  relocalization:           # continue from an existing node of the own component nearby
    enabled: true
    radius_m: 0.6
    max_candidates: 3
    min_overlap_ratio: 0.6
    old_node_gap: 30        # nodes made this many nodes ago may have drifted: they are
    old_radius_m: 2.0       # searched this far, with a correlative search of +- old_window_m
    old_window_m: 1.2
    old_window_rad: 0.25
    retry_after_nodes: 10   # an old node that did not match waits this many new nodes
  correlative_fallback:     # when WSM fails, a correlative search around the prediction
    enabled: true
    window_m: 0.6
    window_rad: 0.7
  lost_after_failures: 8    # consecutive failed matches before a new component starts
  odometry_gate:            # with the odometry prior: refuse a match this far from the
    translation_m: 0.0      # odometry's prediction (0 = off; the live missions use 0.15 m)
    rotation_rad: 0.0
    unsettled: false        # also refuse a match that never settled (live missions: true)
  odometry_bridge:          # with the odometry prior: a scan that does not match becomes a
    enabled: true           # node linked by the odometry increment instead (never lost), when
                            # the odometry puts it out of the current node's reach and no gate
                            # refused its match (slam/robot_slam.h);
    sigma_floor_m: 0.03     # its sigma = floor + per_m * distance (+ per_rad * |turn|)
    sigma_per_m: 0.1
    sigma_m_per_rad: 0.15   # translation sigma per radian turned (turns on the spot slip)
    sigma_floor_rad: 0.02
    sigma_rad_per_rad: 0.15
    sigma_rad_per_m: 0.05
  matcher:                  # Weighted Scan Matcher (Pfister et al. 2002)
    range_sigma_m: 0.01
    max_iterations: 30
    initial_gate_m: 0.6
    final_gate_m: 0.12
    min_correspondences: 20
    min_overlap_ratio: 0.25
    point_to_point_without_normal: false  # pair reference points with no fitted normal too
    drop_blobs_narrower_than_m: 0.8  # where there are other robots (an input of several), narrow
                                     # blobs before the walls (other robots) are left out
  prior:                    # every step's prior and its uncertainty (slam/step_prior.h)
    gate_chi2: 16.3         # an accepted match lands within this squared Mahalanobis distance
    noise_rate: 0.05        # the prior's noise scale is learnt from the log at this rate
    motion_sigma_floor_m: 0.05  # the constant-velocity model's noise (without odometry):
    motion_sigma_per_m: 0.5     # floor + per metre + per radian of the last displacement
    motion_sigma_m_per_rad: 0.0
    motion_sigma_floor_rad: 0.03
    motion_sigma_rad_per_rad: 0.5
    motion_sigma_rad_per_m: 0.1
  scan_to_map:              # when the prior's window exceeds the matcher's basin or the match
    enabled: true           # fails: branch-and-bound search against the local map of recent
    step_m: 0.3             # nodes, refined by WSM (slam/scan_to_map.h)
    step_rad: 0.2
    nodes: 8
    radius_m: 15.0
    resolution_m: 0.1
    min_score: 0.2
    point_to_point: true
    sigmas: 4.0             # the window: this many sigmas of the prior, at most max_window_*
    max_window_m: 2.0
    max_window_rad: 3.15
loop_closure:               # before the outputs, on a copy of the graph (slam/loop_closure.h)
  enabled: true
  min_node_gap: 30          # landmark pairs on one track: nodes at least this far apart
  max_node_distance_m: 4.0
  max_correction_m: 1.5     # landmark-implied drift beyond this is not believed
  search_window_m: 0.6      # correlative search around the landmark's guess
  search_window_rad: 0.12
  min_overlap_ratio: 0.55
  max_match_from_guess_m: 0.35
  max_pairs_per_landmark: 6
  proximity: true           # also match nearby nodes without a landmark (other robots', or
  proximity_stride: 1       # the own track's proximity_min_node_gap back), from every node,
  proximity_min_node_gap: 30
  proximity_radius_m: 2.0   # within this distance and heading of the node, or within
  proximity_radius_per_median_range: 1.0  # this many median ranges of its scan if farther
                            # (0 = off: a hall's parallel passes metres apart stay open,
                            # slam/loop_closure.h)
  proximity_max_heading_rad: 0.8
  proximity_window_m: 0.3   # the search window: proximity_drift_sigmas of the uncertainty of
  proximity_window_rad: 0.08  # the two nodes' relative pose (composed along the links between
  proximity_max_window_m: 3.0  # them), no less than proximity_window_*, no more than
  proximity_max_window_rad: 0.5  # proximity_max_window_*
  proximity_drift_sigmas: 3.0
  proximity_min_score: 0.45  # the search's mean likelihood of the node's points
  proximity_ambiguity_ratio: 0.9  # refused as ambiguous when a pose over ambiguity_radius_m
  proximity_ambiguity_radius_m: 0.3  # from the found one scores this share of its score too
  gate_chi2: 16.3           # a match must land within this of the prediction (Mahalanobis^2)
  proximity_consensus: true  # a match moving its node beyond proximity_window_* is refused when
  proximity_consensus_nodes: 10  # more closures from nodes this close on its track disagree
  proximity_consensus_m: 0.2  # with its correction (beyond these) than agree
  proximity_consensus_rad: 0.05
  proximity_passes: 1
  covariance_floor_m: 0.01  # added to every link's sigma before the refit: WSM's own
  covariance_floor_rad: 0.003  # covariance is over-confident along its strong directions
  loss_scale: 3.0           # Cauchy scale (whitened units) on the closures; 0 = no robust loss
  audit_max_sigma: 5.0      # after the refit a closure this many sigmas off is dropped (0 = keep),
                            # and so are the closures near a sequential link (or a run of
                            # them) stretched this far
  online_every_nodes: -1    # also close loops and refit the graph the SLAM goes on from every
                            # this many new nodes of the whole graph, in live missions and
                            # replays alike; 0 = only before the outputs; -1 = every 25
  online_proximity: true    # online passes close proximity loops too (else landmarks only)
map:
  resolution_m: 0.05
  max_range_m: 30.0
  margin_m: 1.0
  max_megapixels: 50.0     # a larger map is written coarser (resolution doubled until it fits)
  clear_no_echo_beams: false
