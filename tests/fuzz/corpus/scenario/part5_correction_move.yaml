# Token Test Part V (thesis §5.2.2, a correction of a place): "Move the red square to the left."
# … "No, to the right." — the running Move is withdrawn and made again with the new place: the
# square ends 15 cm to the right of where it was (further right of the yellow circle that stood
# to its left), never to the left; nothing else moves.
name: token-part5-correction-move
seed: 230
duration: 40
motivations: [collision, social]
scene:
  objects:
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.45, 0.0]}
    - {id: large_yellow_circle, shape: cylinder, radius: 0.03, length: 0.03, color: yellow, mass: 0.08, at: [0.45, 0.16]}
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.60, 0.16], yaw: 0.3}
events:
  - {at: 2.0, say: "Move the red square to the left."}
  - {at: 5.0, say: "No, to the right."}
expect:
  - {relation: [large_red_square, right_of, large_yellow_circle]}
  - {distance: [large_red_square, large_yellow_circle], min: 0.24, max: 0.36}
  - {never: {relation: [large_red_square, left_of, large_yellow_circle]}}
  - {never: {distance: [large_red_square, large_yellow_circle], max: 0.08}}
  - {moved: large_yellow_circle, max: 0.03}
  - {moved: large_blue_square, max: 0.03}
  - {never: {said: "can't"}}
