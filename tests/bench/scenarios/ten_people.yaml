name: bench_ten_people
description: >
  Ten people walking in front of the standing shopping robot, for the
  laser people benchmark (BM_LegsAndTrackingTenPeople): five cross the
  laser view, five walk towards and away from the robot, so legs occlude
  each other. Laser only.
seed: 5
duration: 40
robot:
  type: diff_drive
  pose: [1.0, 6.0, 0]
map:
  walls:
    - {from: [0, 0], to: [10, 0]}
    - {from: [10, 0], to: [10, 12]}
    - {from: [10, 12], to: [0, 12]}
    - {from: [0, 12], to: [0, 0]}
people:
  - name: crossing_1
    pose: [2.8, 2.5, 90]
    script:
      - {at: 0.0, do: walk_to, target: [2.8, 9.5], speed: 1.0}
      - {do: walk_to, target: [2.8, 2.5], speed: 1.0}
      - {do: walk_to, target: [2.8, 9.5], speed: 1.0}
      - {do: walk_to, target: [2.8, 2.5], speed: 1.0}
      - {do: walk_to, target: [2.8, 9.5], speed: 1.0}
      - {do: walk_to, target: [2.8, 2.5], speed: 1.0}
  - name: crossing_2
    pose: [4.2, 9.5, -90]
    script:
      - {at: 0.4, do: walk_to, target: [4.2, 2.5], speed: 1.1}
      - {do: walk_to, target: [4.2, 9.5], speed: 1.1}
      - {do: walk_to, target: [4.2, 2.5], speed: 1.1}
      - {do: walk_to, target: [4.2, 9.5], speed: 1.1}
      - {do: walk_to, target: [4.2, 2.5], speed: 1.1}
      - {do: walk_to, target: [4.2, 9.5], speed: 1.1}
  - name: crossing_3
    pose: [5.6, 2.5, 90]
    script:
      - {at: 0.8, do: walk_to, target: [5.6, 9.5], speed: 1.2}
      - {do: walk_to, target: [5.6, 2.5], speed: 1.2}
      - {do: walk_to, target: [5.6, 9.5], speed: 1.2}
      - {do: walk_to, target: [5.6, 2.5], speed: 1.2}
      - {do: walk_to, target: [5.6, 9.5], speed: 1.2}
      - {do: walk_to, target: [5.6, 2.5], speed: 1.2}
  - name: crossing_4
    pose: [7.0, 9.5, -90]
    script:
      - {at: 1.2, do: walk_to, target: [7.0, 2.5], speed: 1.3}
      - {do: walk_to, target: [7.0, 9.5], speed: 1.3}
      - {do: walk_to, target: [7.0, 2.5], speed: 1.3}
      - {do: walk_to, target: [7.0, 9.5], speed: 1.3}
      - {do: walk_to, target: [7.0, 2.5], speed: 1.3}
      - {do: walk_to, target: [7.0, 9.5], speed: 1.3}
  - name: crossing_5
    pose: [8.4, 2.5, 90]
    script:
      - {at: 1.6, do: walk_to, target: [8.4, 9.5], speed: 1.4}
      - {do: walk_to, target: [8.4, 2.5], speed: 1.4}
      - {do: walk_to, target: [8.4, 9.5], speed: 1.4}
      - {do: walk_to, target: [8.4, 2.5], speed: 1.4}
      - {do: walk_to, target: [8.4, 9.5], speed: 1.4}
      - {do: walk_to, target: [8.4, 2.5], speed: 1.4}
  - name: walking_1
    pose: [2.5, 3.0, 0]
    script:
      - {at: 0.0, do: walk_to, target: [8.5, 3.0], speed: 0.9}
      - {do: walk_to, target: [2.5, 3.0], speed: 0.9}
      - {do: walk_to, target: [8.5, 3.0], speed: 0.9}
      - {do: walk_to, target: [2.5, 3.0], speed: 0.9}
      - {do: walk_to, target: [8.5, 3.0], speed: 0.9}
      - {do: walk_to, target: [2.5, 3.0], speed: 0.9}
  - name: walking_2
    pose: [8.5, 4.4, 180]
    script:
      - {at: 0.3, do: walk_to, target: [2.5, 4.4], speed: 1.0}
      - {do: walk_to, target: [8.5, 4.4], speed: 1.0}
      - {do: walk_to, target: [2.5, 4.4], speed: 1.0}
      - {do: walk_to, target: [8.5, 4.4], speed: 1.0}
      - {do: walk_to, target: [2.5, 4.4], speed: 1.0}
      - {do: walk_to, target: [8.5, 4.4], speed: 1.0}
  - name: walking_3
    pose: [2.5, 7.6, 0]
    script:
      - {at: 0.6, do: walk_to, target: [8.5, 7.6], speed: 1.1}
      - {do: walk_to, target: [2.5, 7.6], speed: 1.1}
      - {do: walk_to, target: [8.5, 7.6], speed: 1.1}
      - {do: walk_to, target: [2.5, 7.6], speed: 1.1}
      - {do: walk_to, target: [8.5, 7.6], speed: 1.1}
      - {do: walk_to, target: [2.5, 7.6], speed: 1.1}
  - name: walking_4
    pose: [8.5, 9.0, 180]
    script:
      - {at: 0.9, do: walk_to, target: [2.5, 9.0], speed: 1.2}
      - {do: walk_to, target: [8.5, 9.0], speed: 1.2}
      - {do: walk_to, target: [2.5, 9.0], speed: 1.2}
      - {do: walk_to, target: [8.5, 9.0], speed: 1.2}
      - {do: walk_to, target: [2.5, 9.0], speed: 1.2}
      - {do: walk_to, target: [8.5, 9.0], speed: 1.2}
  - name: walking_5
    pose: [2.5, 5.2, 0]
    script:
      - {at: 1.2, do: walk_to, target: [8.5, 5.2], speed: 1.3}
      - {do: walk_to, target: [2.5, 5.2], speed: 1.3}
      - {do: walk_to, target: [8.5, 5.2], speed: 1.3}
      - {do: walk_to, target: [2.5, 5.2], speed: 1.3}
      - {do: walk_to, target: [8.5, 5.2], speed: 1.3}
      - {do: walk_to, target: [2.5, 5.2], speed: 1.3}
sensors:
  camera:
    enabled: false
