# Token Test Part V (thesis §5.2.1, sequencing): "Before touching the large red square, touch the
# large red circle." — the large red circle first, then the large red square, nothing else.
name: token-part5-before-sizes
seed: 140
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.48, 0.05]}
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.56, 0.15], yaw: -0.2}
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.40, -0.05], yaw: -0.2}
    - {id: small_red_circle, shape: cylinder, radius: 0.018, length: 0.025, color: red, mass: 0.08, at: [0.40, 0.05]}
    - {id: small_red_square, shape: box, size: [0.03, 0.03, 0.03], color: red, mass: 0.08, at: [0.40, -0.15], yaw: 0.1}
    - {id: large_yellow_circle, shape: cylinder, radius: 0.03, length: 0.03, color: yellow, mass: 0.08, at: [0.48, -0.05]}
events:
  - {at: 2.0, say: "Before touching the large red square, touch the large red circle."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_red_circle, large_red_square], only: true, in_order: true}
  - {never: {said: "can't"}}
