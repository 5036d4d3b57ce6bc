# The heel controller of thesis 3.5.6 composed as a channel (README.md of
# plugins/autopilots/control_channels): a PID on the heel, u in [-1, 1]; a switch with
# hysteresis depowers with flat while u > 0; the crew goes from in (u = -1) to out
# (u >= 0). The Moth (boats/moth/moth.yaml) in displacement mode at 4.9 kn, TWA 90 deg
# in 10 kn, heave, roll and pitch free (surge, sway and yaw held), as the heel
# controller's own test (plugins/autopilots/heel_controller/test/moth_heel_test.cpp),
# the crew starting at 0.65 m and full power: the pid's offset -0.48 is the u that
# puts the crew there (1.25 m x (1 - 0.48)), so the run starts without a bump.
name: moth_heel_channel
boat: ../../../boats/moth/moth.yaml
environment: [{model: constant_wind, parameters: {tws: 10 kn, twd: 90 deg}}]
initial:
  velocity: [4.9 kn, 0 kn, 0 kn]
  adjustments: {crew_x: -0.6 m, crew_y: 0.65 m, flap_trim: 2 deg, gearing: 0.5, rudder_rake: 1 deg, flat: 1}
dofs: [heave, roll, pitch]
controllers:
  - autopilot: control_channels
    parameters:
      channels:
        - name: heel
          blocks:
            - {name: heel_pid, type: pid, input: heel, setpoint: 0 deg, kp: 0.3 /deg, ki: 0.03 /deg/s,
               kd: 0.3 s/deg, min: -1, max: 1,
               offset: -0.48}
            # overpowered: depower, flat = 1 - 0.9 u; else full power
            - {name: depower, type: gain, input: heel_pid, gain: -0.9}
            - {name: flat_depowered, type: sum, inputs: '+depower', bias: 1}
            - {name: overpowered, type: switch, input: heel_pid, threshold: 0, hysteresis: 0.02,
               when_on: flat_depowered, when_off: 1}
            - {name: flat_cmd, type: limiter, input: overpowered, min: 0.1, max: 1}
            # the crew: in at u = -1, out at u >= 0
            - {name: crew_out, type: gain, input: heel_pid, gain: 1.25 m}
            - {name: crew_y_u, type: sum, inputs: '+crew_out', bias: 1.25 m}
            - {name: crew_range, type: limiter, input: crew_y_u, min: 0 m, max: 1.25 m}
            - {name: crew_cmd, type: rate_limiter, input: crew_range, rate: 0.6 m/s,
               initial: adjustment.crew_y}
          outputs:
            - {adjustment: flat, from: flat_cmd}
            - {adjustment: crew_y, from: crew_cmd}
time: {duration: 20 s, step: 0.005 s}
stop: {max_heel: 45 deg, max_pitch: 30 deg}
outputs:
  - {sink: csv, every: 0.05 s, parameters: {file: "{run}.csv", precision: 12}}
