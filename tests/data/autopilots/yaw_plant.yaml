# A test plant for heading control (plugins/autopilots/pid tests): a disc turning about
# z with linear yaw damping and a helm moment, run with yaw the only free DOF, so that
#   Izz r' = -c r + M helm,  psi' = r   ->   r' = -2 r + 2 helm  (1/s^2 per unit helm)
# with Izz = 100 kg * (1 m)^2, c = 200 N*m*s/rad and M = 200 N*m.
name: yaw_plant
description: Yaw-only test plant, first order in yaw rate, driven by a helm moment
mass:
  parts:
    - {name: disc, mass: 100 kg, cg: [0 m, 0 m, 0 m], gyradius: [1 m, 1 m, 1 m]}
adjustments:
  helm:
    unit: "1"
    range: [-1, 1]
    rate: 2 /s
    initial: 0
    doc: fraction of the helm moment, positive turns to starboard
elements:
  helm_moment:
    model: fixed_wrench
    parameters:
      moment: [0 N*m, 0 N*m, 200 N*m]
      scale_by: helm
  damping:
    model: linear_spring_damper
    parameters:
      angular_damping: [0 N*m*s/rad, 0 N*m*s/rad, 200 N*m*s/rad]
integrator:
  name: rk4
