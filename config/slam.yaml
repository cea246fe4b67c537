# manifold SLAM configuration: the per-robot pipeline (Pfingsthorn, Slamet, Visser 2007) and
# the map renderer. These are the built-in defaults; `manifold replay --config FILE` and the
# mission files read the same keys. Units are in the key names.
slam:
  # none: the last estimate seeds each match (the paper's way; motion along a featureless
  # corridor is then unobservable); constant_velocity: the last displacement repeated (still
  # laser only); odometry: the odometry increment (when the log or robot has it).
  motion_prior: constant_velocity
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
  matcher:                  # Weighted Scan Matcher (Pfister et al. 2002)
    range_sigma_m: 0.01
    max_iterations: 30
    initial_gate_m: 0.6
    final_gate_m: 0.12
    min_correspondences: 20
    min_overlap_ratio: 0.25
map:
  resolution_m: 0.05
  max_range_m: 30.0
  margin_m: 1.0
  clear_no_echo_beams: false
