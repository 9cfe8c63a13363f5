# A short corridor where the seated user only gestures: forward at 1 s, a
# raised hand (emergency stop) at 6 s, left at 8.5 s, right at 12 s. The
# camera runs at 10 Hz to keep the escort tests quick.
name: escort_gestures
seed: 5
duration: 15
robot: {type: humanoid_wheelchair, pose: [0, 0, 0], max_linear_speed: 0.3,
        max_angular_speed: 0.3, max_linear_accel: 0.3}
map:
  walls:
    - {from: [-3, -3], to: [12, -3]}
    - {from: [-3, 3], to: [12, 3]}
sensors:
  camera: {rate: 10}
people:
  - name: user
    role: wheelchair_user
    face: 3
    body: 2
    upper_color: [60, 100, 170]
    lower_color: [40, 40, 40]
    script:
      - {at: 1, do: point, direction: FORWARD, duration: 2}
      - {at: 6, do: raise_hand, duration: 1.5}
      - {at: 8.5, do: point, direction: LEFT, duration: 2}
      - {at: 12, do: point, direction: RIGHT, duration: 2}
