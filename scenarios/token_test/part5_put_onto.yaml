# Token Test Part V (thesis §5.2, §4.9): "Put the yellow square onto the red circle." — carried
# across the table, from the robot's right to its left; nothing else moves.
name: token-part5-put-onto
seed: 242
duration: 32
motivations: [collision, social]
scene:
  objects:
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.44, -0.14]}
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.48, 0.12]}
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.56, -0.02], yaw: 0.5}
events:
  - {at: 2.0, say: "Put the yellow square onto the red circle."}
expect:
  - {said: "^okay$"}
  - {relation: [large_yellow_square, on, large_red_circle]}
  - {moved: large_red_circle, max: 0.02}
  - {moved: large_blue_square, max: 0.02}
  - {never: {said: "can't"}}
