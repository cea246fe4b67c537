# manifold mission: two robots map the small test room; a quick check of the whole loop.
# Serve it with
#   manifold sim --world maps/testroom/world.yaml
# Keys and defaults: src/io/mission_config.h. Times are simulation seconds unless stated.
server: {host: 127.0.0.1, port: 3000}  # the simulator (USARSim or manifold sim)
duration_s: 60                         # the mission ends at this simulation time
autosave_period_s: 20                  # outputs written this often; 0 = only at the end
status_period_s: 5                     # wall seconds between status lines
reconnect: true                        # a robot whose connection drops reconnects and respawns
robots:                                # start tags are the world's start_poses
  - {name: Alpha, class: USARBot.P2AT, start: Start1}
  - {name: Bravo, class: USARBot.P2AT, start: Start2}
rfid_drop:                             # the robots mark their way with RFID tags
  enabled: true
  every_m: 3.0                         # a small room: drop more often
  min_spacing_m: 2.0
  max_tags: 10
exploration:
  replan_period_s: 2.0                 # frontiers are reassigned at least this often
  controller:
    max_speed_mps: 0.4                 # tight room: a little slower
  frontier:
    min_size_m: 0.5                    # a small room: smaller frontiers still matter
