# The reference for heading_channel.yaml: the pid plugin's own heading test
# (plugins/autopilots/pid/test/pid_simulation_test.cpp), the yaw plant
# r' = -2 r + 2 helm turned from 010 to 350 deg by a PD, kp 2 /rad, kd 0.4 s/rad.
name: heading_pid
boat: ../autopilots/yaw_plant.yaml
environment: [{model: constant_wind, parameters: {tws: 0 kn}}]
initial: {attitude: [0 deg, 0 deg, 10 deg]}
dofs: [yaw]
controllers:
  - autopilot: pid
    parameters:
      loops:
        - {adjustment: helm, measure: heading, setpoint: 350 deg, kp: 2 /rad, kd: 0.4 s/rad,
           output_min: -1, output_max: 1}
time: {duration: 8 s, step: 0.01 s}
outputs:
  - {sink: csv, every: 0 s, parameters: {file: "{run}.csv", precision: 17}}
