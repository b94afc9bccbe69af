# Token Test Part V (thesis §5.2.1, sequencing): "First touch the large red square and then touch
# the large white circle." — the large red square first, then the large white circle, nothing
# else.
name: token-part5-first-sizes
seed: 141
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.40, 0.15], yaw: -0.3}
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.56, -0.05]}
    - {id: small_white_circle, shape: cylinder, radius: 0.018, length: 0.025, color: white, mass: 0.08, at: [0.40, -0.15]}
    - {id: small_red_square, shape: box, size: [0.03, 0.03, 0.03], color: red, mass: 0.08, at: [0.56, 0.05], yaw: -0.3}
    - {id: large_white_square, shape: box, size: [0.05, 0.05, 0.05], color: white, mass: 0.08, at: [0.40, 0.05], yaw: 0.2}
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.56, 0.15]}
events:
  - {at: 2.0, say: "First touch the large red square and then touch the large white circle."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_red_square, large_white_circle], only: true, in_order: true}
  - {never: {said: "can't"}}
