# Token Test Part V (thesis §5.2, Section 4; §4.9): "Put the yellow square beside the blue
# circle." — the square is carried to a place 15 cm beside the blue circle from the robot's point
# of view and let go there; nothing else moves.
name: token-part5-put-beside
seed: 204
duration: 32
motivations: [collision, social]
scene:
  objects:
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.42, 0.16], yaw: 0.3}
    - {id: large_blue_circle, shape: cylinder, radius: 0.03, length: 0.03, color: blue, mass: 0.08, at: [0.46, -0.10]}
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.56, -0.18], yaw: 0.4}
    - {id: large_green_circle, shape: cylinder, radius: 0.03, length: 0.03, color: green, mass: 0.08, at: [0.58, 0.14]}
events:
  - {at: 2.0, say: "Put the yellow square beside the blue circle."}
expect:
  - {said: "^okay$"}
  - {relation: [large_yellow_square, beside, large_blue_circle]}
  - {distance: [large_yellow_square, large_blue_circle], min: 0.08, max: 0.22}
  - {moved: large_blue_circle, max: 0.03}
  - {moved: large_red_square, max: 0.03}
  - {moved: large_green_circle, max: 0.03}
  - {never: {said: "can't"}}
