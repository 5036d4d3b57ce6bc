# The Moth (boats/moth/moth.yaml) foiling at 12 kn (surge held) on a reach, TWS 12 kn,
# TWA 90 deg, heave and pitch free (roll and yaw held), started at the ride height the
# wand holds with flap_trim 2 deg (0.807 m above the surface at the body origin, pitch
# 1.006 deg; found by running the same boat without a controller for 10 s). The wand
# alone is a proportional height loop; a channel adds a PI on the measured height that
# moves the wand's neutral flap (flap_trim), so the height follows a target, stepped
# up 5 cm at 2 s. The lag is a sensor filter; the rate limiter keeps the demand within
# the adjustment's 5 deg/s so the pid's anti-windup reads what the flap did.
name: moth_ride_height
boat: ../../../boats/moth/moth.yaml
environment: [{model: constant_wind, parameters: {tws: 12 kn, twd: 90 deg}}]
initial:
  position: [0 m, 0 m, -0.807 m]
  attitude: [0 deg, 1.006 deg, 0 deg]
  velocity: [12 kn, 0 kn, 0.1084 m/s]
  adjustments: {crew_x: -0.35 m, crew_y: 0.9 m, flap_trim: 2 deg, gearing: 0.5, rudder_rake: 1 deg, flat: 0.55}
dofs: [heave, pitch]
controllers:
  - autopilot: control_channels
    parameters:
      channels:
        - name: ride_height
          blocks:
            - {name: target, type: time_table, interpolation: step,
               table: [{time: 0 s, value: 0.807 m}, {time: 2 s, value: 0.857 m}]}
            - {name: height_sensed, type: lag, input: height, time_constant: 0.05 s}
            - {name: height_pi, type: pid, input: height_sensed, setpoint: target, kp: 40 deg/m,
               ki: 120 deg/m/s, min: -5 deg, max: 8 deg, actuator: adjustment.flap_trim}
            - {name: flap_cmd, type: rate_limiter, input: height_pi, rate: 5 deg/s, initial: adjustment.flap_trim}
          outputs:
            - {adjustment: flap_trim, from: flap_cmd}
time: {duration: 8 s, step: 0.005 s}
stop: {max_pitch: 30 deg}
outputs:
  - {sink: csv, every: 0 s, parameters: {file: "{run}.csv", precision: 12}}
