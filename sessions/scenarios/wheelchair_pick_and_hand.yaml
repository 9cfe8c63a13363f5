name: wheelchair_pick_and_hand
description: >
  Seed 000, experiment VI.A (picking up and handing over). The operator asks
  the robot to fetch something (Leave wheelchair); the seated user points
  right at a bottle on the floor. The robot lets go of the grip bar, backs
  away, walks along the pointed direction until its head camera sees the
  bottle, walks up to it and picks it up, walks back to where it left the
  chair by odometry (which drifts, so it does not arrive exactly there),
  finds the grip bar with the particle filter, steps up to it if it is out of
  the hands' reach, grasps it, and hands the bottle over once the user looks
  back (face found). A low cabinet by the far wall is not what was pointed at.
seed: 22
duration: 80
robot:
  type: humanoid_wheelchair
  pose: [0.0, 0.0, 0]
  max_linear_speed: 0.3
  max_angular_speed: 0.4
  max_linear_accel: 0.3
  odometry_drift: 0.03
map:
  walls:
    - {from: [-3, -3.5], to: [6, -3.5]}
    - {from: [6, -3.5], to: [6, 3]}
    - {from: [6, 3], to: [-3, 3]}
    - {from: [-3, 3], to: [-3, -3.5]}
  boxes:
    - {name: cabinet, center: [4.0, -2.9], size: [1.2, 0.5, 0.9], color: [110, 80, 50]}
  objects:
    - {name: bottle, position: [1.3, -2.2, 0.0], radius: 0.035, height: 0.22, color: [40, 130, 210]}
people:
  - name: keiko
    role: wheelchair_user
    face: 9
    body: 5
    upper_color: [200, 180, 150]
    lower_color: [60, 50, 90]
    script:
      - {at: 3, do: point, direction: RIGHT, duration: 3}
      - {at: 64, do: look_back, duration: 5}
commands:
  - {at: 1, command: LEAVE_WHEELCHAIR}
