# manifold mission: eight robots explore the large floor (two office wings and a warehouse).
# Serve it with
#   manifold sim --world maps/large/world.yaml
# Keys and defaults: src/io/mission_config.h. Times are simulation seconds unless stated.
server: {host: 127.0.0.1, port: 3000}  # the simulator (USARSim or manifold sim)
duration_s: 600                        # the mission ends at this simulation time
autosave_period_s: 60                  # outputs written this often; 0 = only at the end
status_period_s: 5                     # wall seconds between status lines
slam_config: slam-live.yaml            # relative to this file: the live SLAM settings
reconnect: true                        # a robot whose connection drops reconnects and respawns
robots:                                # start tags are the world's start_poses
  - {name: Alpha, class: USARBot.P2AT, start: Start1}
  - {name: Bravo, class: USARBot.P2AT, start: Start2}
  - {name: Charlie, class: USARBot.P2AT, start: Start3}
  - {name: Delta, class: USARBot.P2AT, start: Start4}
  - {name: Echo, class: USARBot.P2AT, start: Start5}
  - {name: Foxtrot, class: USARBot.P2AT, start: Start6}
  - {name: Golf, class: USARBot.P2AT, start: Start7}
  - {name: Hotel, class: USARBot.P2AT, start: Start8}
rfid_drop:                             # the robots mark their way with RFID tags
  enabled: true
  every_m: 6.0                         # after this distance travelled since the last drop
  min_spacing_m: 4.0                   # never within this distance of a known tag
  max_tags: 20                         # per robot (the server's releaser holds 20)
exploration:
  replan_period_s: 4.0                 # frontiers are reassigned at least this often
  assignment:
    spread_radius_m: 10.0              # eight robots on a big floor: spread them further
    spread_penalty_m: 20.0
