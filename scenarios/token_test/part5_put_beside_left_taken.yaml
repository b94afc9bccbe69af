# Token Test Part V (thesis §5.2, Section 4; §4.9): "Put the white square beside the red square."
# with the red square's left taken by two circles — "beside" is any side: the square goes to
# another side of the red square (here its right), not onto a circle; nothing else moves.
name: token-part5-put-beside-left-taken
seed: 211
duration: 34
motivations: [collision, social]
scene:
  objects:
    - {id: large_white_square, shape: box, size: [0.05, 0.05, 0.05], color: white, mass: 0.08, at: [0.60, 0.02], yaw: 0.1}
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.46, -0.05], yaw: -0.1}
    - {id: large_yellow_circle, shape: cylinder, radius: 0.03, length: 0.03, color: yellow, mass: 0.08, at: [0.41, 0.12]}
    - {id: large_blue_circle, shape: cylinder, radius: 0.03, length: 0.03, color: blue, mass: 0.08, at: [0.51, 0.12]}
events:
  - {at: 2.0, say: "Put the white square beside the red square."}
expect:
  - {said: "^okay$"}
  - {relation: [large_white_square, beside, large_red_square]}
  - {on_table: large_white_square}
  - {moved: large_red_square, max: 0.03}
  - {moved: large_yellow_circle, max: 0.03}
  - {moved: large_blue_circle, max: 0.03}
  - {never: {said: "can't"}}
