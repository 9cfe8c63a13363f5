name: wheelchair_human_led
description: >
  Seed 000, experiment VI.B (human-led wheelchair pushing). A 24 m corridor:
  even ground, then a rough patch (4-9 m), then a low box on the floor at
  14.5 m. The seated user points forward (go), the attitude monitor stops the
  robot on the rough patch, the user points forward again (resume and
  relearn), the visual obstacle check stops the robot before the box, the
  user looks back (go backward), raises a hand (stop) and points right (turn
  right). Gesture times assume the escort's default pushing speed of
  0.25 m/s (0.15 m/s backward): the rough patch stops the robot at about
  19 s, the box at about 54 s. The run ends 3 s into the right turn: turning
  on in place would swing the chair's corridor onto the right wall (2 m
  away), where the visual obstacle check stops it, as it should.
seed: 21
duration: 72
robot:
  type: humanoid_wheelchair
  pose: [0.0, 0.0, 0]
  max_linear_speed: 0.3
  max_angular_speed: 0.3
  max_linear_accel: 0.3
  wheelchair_mass: 95
map:
  walls:
    - {from: [-2, -2], to: [24, -2]}
    - {from: [-2, 2.5], to: [24, 2.5]}
    - {from: [-2, -2], to: [-2, 2.5]}
    - {from: [24, -2], to: [24, 2.5]}
  boxes:
    - {name: box_on_floor, center: [14.5, 0.0], size: [0.4, 0.8, 0.35], color: [170, 120, 60]}
  floor:
    - {name: rough_patch, type: rough, min: [4.0, -2.0], max: [9.0, 2.5], roughness: 1.2,
       rolling_resistance: 0.05}
people:
  - name: hiro
    role: wheelchair_user
    face: 3
    body: 2
    upper_color: [60, 100, 170]
    lower_color: [40, 40, 40]
    script:
      - {at: 2, do: point, direction: FORWARD, duration: 2.5}
      - {at: 22, do: point, direction: FORWARD, duration: 2.5}
      - {at: 57, do: look_back, duration: 3}
      - {at: 64, do: raise_hand, duration: 2}
      - {at: 69, do: point, direction: RIGHT, duration: 2.5}
