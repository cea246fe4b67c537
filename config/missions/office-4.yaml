# manifold mission: four robots explore the office floor (the default world). Serve it with
#   manifold sim --world maps/office/world.yaml
# Keys and defaults: src/io/mission_config.h. Times are simulation seconds unless stated.
server: {host: 127.0.0.1, port: 3000}  # the simulator (USARSim or manifold sim)
duration_s: 300                        # the mission ends at this simulation time
autosave_period_s: 30                  # outputs written this often; 0 = only at the end
status_period_s: 5                     # wall seconds between status lines
slam_config: slam-live.yaml            # relative to this file: the live SLAM settings
reconnect: true                        # a robot whose connection drops reconnects and respawns
robots:                                # start tags are the world's start_poses
  - {name: Alpha, class: USARBot.P2AT, start: Start1}
  - {name: Bravo, class: USARBot.P2AT, start: Start2}
  - {name: Charlie, class: USARBot.P2AT, start: Start3}
  - {name: Delta, class: USARBot.P2AT, start: Start4}
rfid_drop:                             # the robots mark their way with RFID tags
  enabled: true
  every_m: 6.0                         # after this distance travelled since the last drop
  min_spacing_m: 4.0                   # never within this distance of a known tag
  max_tags: 20                         # per robot (the server's releaser holds 20)
web:                                   # the operator's page; its URL is printed at the start
  enabled: true                        # --web off (or enabled: false) turns it off
  host: 127.0.0.1                      # another address needs the token to view, too
  port: 8080                           # taken: the next free port (port_fallback)
exploration:                           # the built-in defaults (io/mission_config.h), spelled out
  replan_period_s: 4.0                 # frontiers are reassigned at least this often
  controller:
    max_speed_mps: 0.65
    max_turn_radps: 1.2
    safety_distance_m: 0.12            # arcs passing closer to a wall are refused
  cost_grid:
    resolution_m: 0.05                 # as fine as the map: gaps beside rubble are tight
    inflation_margin_m: 0.02
  frontier:
    min_size_m: 1.0                    # smaller frontiers are not worth a trip
  assignment:
    spread_radius_m: 8.0               # goals of different robots are kept this far apart
    spread_penalty_m: 20.0
    max_gain_m: 10.0
