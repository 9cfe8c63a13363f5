name: enroll_live_face
description: >
  Live enrollment from the camera (ENROLL_START, for the live-enrollment
  face test): the user stands 3.4 m in front of the standing robot, facing
  it, and walks slowly towards it to 1.5 m (the capture: a face at every
  size from about 25 to 55 px), turns away and leaves the view. Two others
  (frank dressed like her, gina) then stand facing the robot, and the user
  comes back, facing it from 2 m. Nobody is enrolled at start; with an
  enrollment store configured the backend starts without a user model.
seed: 5
duration: 30
robot:
  type: diff_drive
  pose: [1.0, 5.0, 0]
map:
  walls:
    - {from: [0, 0], to: [8, 0]}
    - {from: [8, 0], to: [8, 10]}
    - {from: [8, 10], to: [0, 10]}
    - {from: [0, 10], to: [0, 0]}
people:
  - name: alice
    role: user
    face: 1
    body: 1
    upper_color: [200, 40, 40]
    lower_color: [30, 30, 80]
    pose: [4.4, 5.0, 180]
    script:
      - {at: 0.5, do: walk_to, target: [2.5, 5.0], speed: 0.35}
      - {do: wait, duration: 0.5}
      - {do: turn, yaw: 0}
      - {do: walk_to, target: [6.0, 8.2], speed: 1.0}
      - {do: wait, duration: 4}
      - {do: walk_to, target: [3.0, 5.0], speed: 0.8}
      - {do: turn, yaw: 180}
      - {do: wait, duration: 8}
  - name: frank
    face: 22
    body: 8
    upper_color: [210, 45, 50]
    lower_color: [35, 35, 75]
    pose: [6.5, 2.0, 150]
    script:
      - {at: 6, do: walk_to, target: [3.2, 4.4], speed: 0.8}
      - {do: turn, yaw: 180}
      - {do: wait, duration: 4}
      - {do: walk_to, target: [3.2, 0.8], speed: 1.0}
  - name: gina
    face: 18
    body: 9
    upper_color: [240, 240, 240]
    lower_color: [90, 70, 50]
    pose: [6.5, 1.5, 120]
    script:
      - {at: 7, do: walk_to, target: [4.2, 5.9], speed: 0.8}
      - {do: turn, yaw: 180}
      - {do: wait, duration: 4}
      - {do: walk_to, target: [6.5, 9.2], speed: 1.0}
