# manifold sim: the simulator core's options (config/sim_config.h). Defaults follow
# /work/shared/usarsim/PROTOCOL.md Part 1 (USARSim 3.x P2AT and its sensors). A world file may
# carry a `sim:` section with the same layout that overrides these. Units are in the key names.
# Robots carry the sensors marked `enabled` (USARBot.ini's AddParts), each under its `name`; a
# rate of 0 also switches a sensor off. What each dialect writes, and where manifold departs
# from the real servers: src/usarsim/PROTOCOL-NOTES.md.
sim:
  physics_step_s: 0.01          # fixed simulation step; longer Step() calls are sub-stepped
  dialect: udk                  # udk (USARSim for UDK, RoboCup 2011-13) or ut2004 (USARSim 3.x,
                                # RoboCup 2006-10); `manifold sim --dialect` overrides it
  server:
    max_connections: 64         # UDK's BotServer MaxConnections; more are refused (logged)
    idle_timeout_s: 120         # wall seconds a connection may stay without INIT; 0 = forever
    write_per_line: false       # one socket write per line, as USARSim's SendLine does
    spawn_delay_s: 0            # sim s from INIT to the robot; commands before it get nothing,
                                # as on a real server that spawns the bot a tick later
  robot:
    wheel_radius_m: 0.13
    wheel_separation_m: 0.4712
    max_wheel_spin_rad_s: 5.385  # about 0.7 m/s
    radius_m: 0.3                # collision disc (walls and other robots)
    battery_life_s: 1200         # STA {Battery}, seconds left; 0 = never runs down
  status:
    rate_hz: 10
  laser:                         # SEN RangeScanner
    enabled: true
    name: Scanner1
    rate_hz: 5
    fov_rad: 3.1415
    resolution_rad: 0.0174       # 181 beams = floor(fov / resolution) + 1
    min_range_m: 0.1
    max_range_m: 20.0            # no echo reads max_range_m
    noise_sigma_m: 0.01
    mount_x_m: 0.144             # laser position on the robot (x forward, y left)
    mount_y_m: 0.0
    mount_yaw_rad: 0.0
  odometry:
    enabled: true
    name: Odometry
    rate_hz: 10
    slip_sigma_sqrt_m: 0.01      # per-wheel travel noise: variance slip^2 * |travel|
  ins:
    enabled: true
    name: INS
    rate_hz: 10
    translation_sigma_sqrt_m: 0.01
    yaw_sigma_sqrt_s: 0.002      # yaw random walk
    yaw_bias_sigma_rad_s: 0.0005 # per-robot gyro bias
  ground_truth:
    enabled: true
    name: GroundTruth
    rate_hz: 10
  rfid:                          # SEN RFID: tags within range_m in line of sight
    enabled: true
    name: RFID
    rate_hz: 2
    range_m: 3.0
    location_sigma_m: 0.0
  victim:                        # SEN VictRFID (2006 rules)
    enabled: true
    name: VictRFID
    rate_hz: 2
    range_m: 6.0
    fov_rad: 0.6981              # 40 degree cone ahead
    location_sigma_m: 0.0
  victim_parts:                  # SEN VictSensor (2007+ rules), when a world asks for it
    enabled: false
    name: VictSensor
    rate_hz: 2
    range_m: 6.0
    fov_rad: 0.6981
    noise_sigma_per_m: 0.05
  releaser:                      # SET {Type RFIDReleaser}
    tags_per_robot: 20
    first_id: 10000
    per_run_ids: true            # each run's released ids start at first_id + 10000 * (a run
                                 # number from the wall clock): no clash after a restart
