name: shopping_trip
description: >
  A shopping street inside a mall: shop fronts on both sides. The user stops
  at two shops, a stranger steps in between robot and user at the first
  stop, and the user turns suddenly back towards the robot near the end.
  Exercises following, stop-and-wait when closer than 1.8 m, coasting through
  an occlusion and recognition before the id is kept.
seed: 51
duration: 90
robot:
  type: diff_drive
  pose: [1.0, 3.0, 0]
map:
  walls:
    - {from: [0, 0], to: [30, 0]}
    - {from: [30, 0], to: [30, 6]}
    - {from: [30, 6], to: [0, 6]}
    - {from: [0, 6], to: [0, 0]}
  boxes:
    - {name: shop_1_counter, center: [8, 5.4], size: [3, 0.8, 1.0], color: [180, 140, 90]}
    - {name: shop_2_counter, center: [18, 0.6], size: [3, 0.8, 1.0], color: [90, 140, 180]}
    # Against the shop fronts, clear of the walkway (people walk through
    # boxes in the simulator, so a path across one is a scenario error).
    - {name: bench, center: [24, 5.4], size: [1.6, 0.5, 0.45], color: [100, 70, 40]}
people:
  - name: alice
    role: user
    face: 1
    body: 1
    upper_color: [200, 40, 40]
    lower_color: [30, 30, 80]
    pose: [2.8, 3.0, 0]
    script:
      - {at: 4, do: walk_to, target: [8.0, 4.4], speed: 1.0}
      - {do: turn, yaw: 90}
      - {do: wait, duration: 8}
      - {do: walk_to, target: [18.0, 1.6], speed: 1.1}
      - {do: turn, yaw: -90}
      - {do: wait, duration: 8}
      - {do: walk_to, target: [26.0, 3.0], speed: 1.0}
      - {do: turn, yaw: 180}
      # Back past the robot, stepping around it as a person does (the
      # simulator lets people walk through the robot).
      - {do: walk_to, target: [25.0, 1.2], speed: 0.9}
      - {do: walk_to, target: [22.0, 1.2], speed: 0.9}
  - name: stranger
    face: 11
    body: 6
    upper_color: [120, 60, 140]
    lower_color: [60, 60, 60]
    pose: [5.0, 0.8, 90]
    script:
      - {at: 12, do: walk_to, target: [6.0, 3.6], speed: 0.9}
      - {do: wait, duration: 4}
      - {do: walk_to, target: [3.0, 5.2], speed: 1.0}
  - name: shopper
    face: 25
    body: 9
    upper_color: [230, 200, 60]
    lower_color: [90, 60, 40]
    pose: [29.0, 4.5, 180]
    script:
      - {at: 20, do: walk_to, target: [2.0, 4.5], speed: 1.2}
commands:
  - {at: 2, command: FOLLOW_ME}
