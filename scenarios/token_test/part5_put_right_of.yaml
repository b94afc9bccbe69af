# Token Test Part V (thesis §5.2, Section 4; §4.9): "Put the white square to the right of the red
# square." — the square is carried to a place 15 cm to the right of the red square from the
# robot's point of view and let go there; nothing else moves.
name: token-part5-put-right-of
seed: 203
duration: 32
motivations: [collision, social]
scene:
  objects:
    - {id: large_white_square, shape: box, size: [0.05, 0.05, 0.05], color: white, mass: 0.08, at: [0.42, -0.16], yaw: 0.1}
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.46, 0.10], yaw: -0.1}
    - {id: large_yellow_circle, shape: cylinder, radius: 0.03, length: 0.03, color: yellow, mass: 0.08, at: [0.58, -0.16]}
    - {id: large_blue_circle, shape: cylinder, radius: 0.03, length: 0.03, color: blue, mass: 0.08, at: [0.58, 0.16]}
events:
  - {at: 2.0, say: "Put the white square to the right of the red square."}
expect:
  - {said: "^okay$"}
  - {relation: [large_white_square, right_of, large_red_square]}
  - {distance: [large_white_square, large_red_square], min: 0.08, max: 0.22}
  - {moved: large_red_square, max: 0.03}
  - {moved: large_yellow_circle, max: 0.03}
  - {moved: large_blue_circle, max: 0.03}
  - {never: {said: "can't"}}
