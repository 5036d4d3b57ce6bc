# The heel PID run of thesis 3.5.6 (tables B.1, B.2): the Moth foiling at TWS 8 kn,
# TWA 70 deg, the sailor at 1.25 m (the thesis's crew range 0 to 1.25 m), the heel held
# at the thesis's 1.426 deg to windward by the heel controller (flat first, then the
# crew), the heading locked as in the thesis's PID tuning and tests, 35 s.
# docs/moth_heel_pid.md compares it with tables B.1 and B.2.
name: moth_heel_pid
description: Moth foiling at TWS 8 kn, TWA 70 deg, heel held by the thesis's heel PID (flat then crew), yaw locked
boat: ../boats/moth/moth.yaml
environment:
  # Wind from 70 deg; the boat heads north: TWA 70 deg on starboard tack.
  - model: constant_wind
    parameters: {tws: 8 kn, twd: 70 deg}
initial:
  # Table B.1's trim: crew_y 1.25 m (the thesis's -1.25 m: its crew sits to windward on
  # the negative side, ours on the positive, starboard side), the heel 1.426 deg to
  # windward, the sail's flat solved for roll (B.1: 0.868). The rudder is the value the
  # same equilibrium with yaw free solves (-0.665 deg); with the heading locked it is
  # only a trim.
  adjustments: {crew_x: -0.35 m, crew_y: 1.25 m, rudder: -0.665 deg, flap_trim: 2 deg, gearing: 0.5,
                rudder_rake: 1 deg}
  equilibrium: {tws: 8 kn, twa: 70 deg, rudder: rudder, roll_by: [flat], heel: 1.426 deg,
                speed: 4.55 m/s, sinkage: -0.57 m}
dofs: [surge, sway, heave, roll, pitch]
controllers:
  # Thesis 3.5.6's procedure: u = PID(heel error) in [-1, 1]; overpowered, the flat
  # goes down first and then the crew out, underpowered the flat up first and then the
  # crew in. Gains: plugins/autopilots/heel_controller/README.md (tuned on this Moth in
  # displacement sailing); they hold this foiling point too (docs/moth_heel_pid.md).
  - autopilot: heel_controller
    parameters:
      target_heel: 1.426 deg
      kp: 0.3 /deg
      ki: 0.03 /deg/s
      kd: 0.3 s/deg
      rate: 0.5 /s
      flat_range: [0.1, 1]
      crew_range: [0 m, 1.25 m]
time:
  duration: 35 s
  step: 0.005 s
  mode: batch
stop:
  max_heel: 45 deg
  max_pitch: 30 deg
outputs:
  - sink: csv
    every: 0.1 s
    parameters: {file: "{run}.csv"}
