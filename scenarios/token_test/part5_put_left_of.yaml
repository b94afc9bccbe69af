# Token Test Part V (thesis §5.2, Section 4; §4.9): "Put the yellow square to the left of the
# green square." — the square is carried to a place 15 cm to the left of the green square from the
# robot's point of view and let go there; nothing else moves.
name: token-part5-put-left-of
seed: 202
duration: 32
motivations: [collision, social]
scene:
  objects:
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.42, 0.16], yaw: -0.3}
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.46, -0.10], yaw: 0.2}
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.56, -0.18]}
    - {id: large_blue_circle, shape: cylinder, radius: 0.03, length: 0.03, color: blue, mass: 0.08, at: [0.58, 0.14]}
events:
  - {at: 2.0, say: "Put the yellow square to the left of the green square."}
expect:
  - {said: "^okay$"}
  - {relation: [large_yellow_square, left_of, large_green_square]}
  - {distance: [large_yellow_square, large_green_square], min: 0.08, max: 0.22}
  - {moved: large_green_square, max: 0.03}
  - {moved: large_red_circle, max: 0.03}
  - {moved: large_blue_circle, max: 0.03}
  - {never: {said: "can't"}}
