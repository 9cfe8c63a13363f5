name: follow_corner
description: >
  A U-shaped corridor with a room off the third leg. The user walks down the
  first leg with the robot 1.8 m behind, then hurries (1.6 m/s, faster than
  the robot's 1.4 m/s) up the second leg, turns left into the third and goes
  through the 1.8 m wide door of the room on its inner side, where she
  steps aside into the room's corner behind the wall between the door and
  the corner she came round (0.5 m from that wall), and turns to face the
  door. From the corridor she is out of the laser's and the camera's line
  of sight until the robot is in the doorway; the robot, 2.5-4 m behind
  after the second leg, keeps 1.8 m from the last point it saw her at and
  so waits in the corridor until her track has coasted out and died (2 s).
  It must drive to where she was last seen, turn to look (she is 1.6 m from
  the doorway, inside the skeleton tracker's 0.8-4 m), verify her by
  recognition and follow her again when she walks off along the room's
  east wall and across it
  (re-tracking: Following -> Lost -> Searching -> Following).
seed: 41
duration: 40
robot:
  type: diff_drive
  pose: [1.0, 1.2, 0]
map:
  walls:
    # Outer walls.
    - {from: [0, 0], to: [12, 0]}
    - {from: [12, 0], to: [12, 10.4]}
    - {from: [12, 10.4], to: [2.5, 10.4]}
    - {from: [2.5, 10.4], to: [2.5, 8.0]}
    - {from: [0, 0], to: [0, 2.4]}
    # Inner walls: the first leg's side, the block between the legs.
    - {from: [0, 2.4], to: [9.6, 2.4]}
    - {from: [9.6, 2.4], to: [9.6, 8.0]}
    - {from: [9.6, 8.0], to: [7.3, 8.0]}
    - {from: [5.5, 8.0], to: [2.5, 8.0]}
    # The room inside the block, its door (x 5.5-7.3) on the third leg.
    - {from: [4.0, 5.0], to: [8.4, 5.0]}
    - {from: [4.0, 5.0], to: [4.0, 8.0]}
    - {from: [8.4, 5.0], to: [8.4, 8.0]}
people:
  - name: alice
    role: user
    face: 1
    body: 1
    upper_color: [200, 40, 40]
    lower_color: [30, 30, 80]
    pose: [2.8, 1.2, 0]
    script:
      - {at: 4, do: walk_to, target: [10.8, 1.2], speed: 1.0}
      - {do: walk_to, target: [10.8, 9.2], speed: 1.6}
      - {do: walk_to, target: [6.4, 9.2], speed: 1.6}
      - {do: walk_to, target: [6.4, 7.5], speed: 1.5}
      - {do: walk_to, target: [8.0, 7.5], speed: 1.5}
      - {do: turn, yaw: 165}
      - {do: wait, duration: 10}
      # Away from the doorway (the robot searched in it), then across the room.
      - {do: walk_to, target: [7.9, 5.8], speed: 0.8}
      - {do: walk_to, target: [4.8, 5.8], speed: 0.8}
commands:
  - {at: 2, command: FOLLOW_ME}
