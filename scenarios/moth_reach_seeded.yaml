# The Moth foiling on a reach, started from the static VPP's equilibrium (issue 6:
# equilibrium-seeded runs) and sailed with all six DOFs free: TWS 12 kn, TWA 90 deg,
# 20 deg of windward heel. The crew hikes out and the sail depowers to hold roll, the
# rudder holds yaw (thesis 3.7.3's trim-to-balance settings, with heel and heading
# demands so the free DOFs are held, not only balanced); the wand holds the ride height.
name: moth_reach_seeded
description: Moth foiling at TWS 12 kn, TWA 90 deg from its static equilibrium, 6 DOF, trim-to-balance
boat: ../boats/moth/moth.yaml
environment:
  # Wind from the east; the boat heads north: TWA 90 deg on starboard tack.
  - model: constant_wind
    parameters: {tws: 12 kn, twd: 90 deg}
initial:
  adjustments: {flat: 1, crew_x: -0.35 m}
  equilibrium: {tws: 12 kn, twa: 90 deg, rudder: rudder, roll_by: [crew_y, flat], heel: 20 deg,
                speed: 9 m/s, sinkage: -0.9 m}
controllers:
  - autopilot: trim_to_balance
    parameters:
      roll: [{adjustment: crew_y}, {adjustment: flat}]
      yaw: [{adjustment: rudder}]
      heel_stiffness: 500 N*m/rad
      heel_damping: 400 N*m*s/rad
      heading_stiffness: 200 N*m/rad
      heading_damping: 300 N*m*s/rad
time:
  duration: 60 s
  step: 0.005 s
  mode: batch
stop:
  max_heel: 60 deg
  max_pitch: 30 deg
outputs:
  - sink: csv
    every: 0.1 s
    parameters: {file: "{run}.csv"}
