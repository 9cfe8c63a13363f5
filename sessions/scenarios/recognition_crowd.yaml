name: recognition_crowd
description: >
  The thesis' online recognition test (4.3.1) in simulation, for
  `attendant-eval recognition`: the robot stands in a 8 m x 10 m room while
  the enrolled user and five other people walk, stop and face the camera at
  0.8-4 m. Two of the others (dan, frank) are dressed like the user (red top,
  dark blue trousers); frank stands facing the robot while the user is out of
  view, erin crosses between robot and user. The skeleton tracker follows at
  most two bodies at once (Kinect v1), so the others take turns in view.
seed: 7
duration: 40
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
    pose: [3.4, 5.0, 180]
    script:
      - {at: 3, do: walk_to, target: [4.4, 5.8], speed: 0.6}
      - {do: walk_to, target: [2.8, 4.6], speed: 0.7}
      - {do: turn, yaw: 180}
      - {do: wait, duration: 2}
      # Out of view to the left for a while: both skeleton slots go to others.
      - {do: walk_to, target: [2.8, 7.6], speed: 0.9}
      - {do: wait, duration: 5}
      - {do: walk_to, target: [3.9, 5.3], speed: 0.8}
      - {do: turn, yaw: 180}
      - {do: wait, duration: 4}
      - {do: walk_to, target: [2.3, 5.0], speed: 0.5}
      - {do: turn, yaw: 180}
      - {do: wait, duration: 3}
      - {do: walk_to, target: [4.6, 4.4], speed: 0.8}
      - {do: turn, yaw: 180}
  - name: dan
    face: 4
    body: 3
    upper_color: [190, 50, 45]
    lower_color: [40, 40, 70]
    pose: [4.6, 8.5, -90]
    script:
      - {at: 1, do: walk_to, target: [4.6, 1.5], speed: 0.9}
      - {at: 14, do: walk_to, target: [3.3, 6.1], speed: 0.8}
      - {do: turn, yaw: 180}
      - {do: wait, duration: 4}
      - {do: walk_to, target: [5.5, 9.0], speed: 1.0}
  - name: frank
    face: 22
    body: 8
    upper_color: [210, 45, 50]
    lower_color: [35, 35, 75]
    pose: [5.8, 3.0, 150]
    script:
      - {at: 8, do: walk_to, target: [3.2, 4.2], speed: 0.8}
      - {do: turn, yaw: 180}
      - {do: wait, duration: 5}
      - {do: walk_to, target: [3.2, 1.0], speed: 0.9}
      - {at: 30, do: walk_to, target: [3.6, 5.8], speed: 0.8}
      - {do: turn, yaw: 180}
  - name: erin
    face: 15
    body: 7
    upper_color: [60, 160, 80]
    lower_color: [20, 20, 20]
    pose: [2.8, 1.5, 90]
    script:
      - {at: 22, do: walk_to, target: [2.8, 8.5], speed: 1.1}
      - {at: 33, do: walk_to, target: [4.2, 6.5], speed: 0.7}
      - {do: turn, yaw: 180}
  - name: gina
    face: 18
    body: 9
    upper_color: [240, 240, 240]
    lower_color: [90, 70, 50]
    pose: [4.0, 2.6, 90]
    script:
      - {at: 9, do: walk_to, target: [4.0, 3.6], speed: 0.5}
      - {do: turn, yaw: 180}
      - {do: wait, duration: 6}
      - {do: walk_to, target: [5.4, 7.5], speed: 0.9}
      - {at: 27, do: walk_to, target: [3.4, 3.8], speed: 0.8}
      - {do: turn, yaw: 180}
  - name: hank
    face: 27
    body: 10
    upper_color: [30, 30, 30]
    lower_color: [30, 30, 30]
    pose: [1.8, 8.5, -60]
    script:
      - {at: 15, do: walk_to, target: [4.8, 1.2], speed: 1.2}
      - {at: 30, do: walk_to, target: [1.8, 8.5], speed: 1.2}
