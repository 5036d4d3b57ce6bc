# heading_pid.yaml's loop composed from blocks: the PD (the same law, pid_law.hpp),
# then the helm's range and rate as a limiter and a rate limiter (the host applies the
# same range and rate, which then never act): the response must be the pid plugin's.
name: heading_channel
boat: ../autopilots/yaw_plant.yaml
environment: [{model: constant_wind, parameters: {tws: 0 kn}}]
initial: {attitude: [0 deg, 0 deg, 10 deg]}
dofs: [yaw]
controllers:
  - autopilot: control_channels
    parameters:
      channels:
        - name: heading
          blocks:
            - {name: course, type: constant, value: 350 deg}
            - {name: heading_pd, type: pid, input: heading, setpoint: course, kp: 2 /rad, kd: 0.4 s/rad,
               actuator: adjustment.helm}
            - {name: helm_range, type: limiter, input: heading_pd, min: -1, max: 1}
            - {name: helm_rate, type: rate_limiter, input: helm_range, rate: 2 /s, initial: adjustment.helm}
          outputs:
            - {adjustment: helm, from: helm_rate}
time: {duration: 8 s, step: 0.01 s}
outputs:
  - {sink: csv, every: 0 s, parameters: {file: "{run}.csv", precision: 17}}
